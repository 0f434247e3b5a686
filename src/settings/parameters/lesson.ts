/** The guided lesson shown (src/lessons/) and its step: shared by both sides, read by the lesson chunk, not the shader. */
import { num, text } from '../parameterSpec.ts';

/** The built-in lessons (src/lessons/builtin/); their texts load only when one is opened. */
export const BUILTIN_LESSON_IDS = ['method', 'curvature', 'methods'] as const;
/** The most steps a lesson may have. */
export const MAX_LESSON_STEPS = 100;

export const LESSON_PARAMETERS = {
  /** '' (none), a built-in lesson's id, or the address of a lesson file (docs/lessons.md). */
  lesson: text('Lesson', 'lesson', BUILTIN_LESSON_IDS, 2048, { default: '' }),
  /** The lesson's step, from 1. */
  lessonStep: num('Lesson', 'lesson step', 1, MAX_LESSON_STEPS, 1, { default: 1 }),
} as const;
