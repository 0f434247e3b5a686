/** The lesson's tooltips; the step acts only while a lesson is open. */
import type { PanelDeclarations } from '../parameterPanel.ts';
import type { LESSON_PARAMETERS } from './lesson.ts';

export const LESSON_PANEL: PanelDeclarations<typeof LESSON_PARAMETERS> = {
  lesson: {
    help: 'A guided lesson: method (the paper step by step), curvature (how it is estimated), methods (the paper against its peers), or the address of a lesson file (docs/lessons.md). Each step sets the view; Esc leaves it and keeps the picture.',
  },
  lessonStep: {
    help: "The lesson's step, from 1: opening one applies exactly its settings.",
    shownWhen: (settings) => settings.lesson !== '',
  },
};
