/**
 * The printable handout of a lesson ("Print lesson", `?handout=1`): every step's picture,
 * rendered from its own settings, beside its title and text (and the step's figure), on one page; print CSS
 * (lesson.css) leaves only this page. Text nodes only, as the card.
 */
import type { Lesson } from './lessonFormat.ts';
import { setNotation } from './setNotation.ts';
import { lessonFigureElement } from './lessonFigureElement.ts';

export async function buildHandout(lesson: Lesson, pictureOf: (step: number) => Promise<string>, close: () => void): Promise<HTMLElement> {
  const page = document.createElement('section');
  page.className = 'lesson-handout';
  page.setAttribute('aria-label', `handout: ${lesson.title}`);
  const bar = document.createElement('div');
  bar.className = 'lesson-handout__bar';
  const title = document.createElement('h1');
  title.textContent = lesson.title;
  const print = document.createElement('button');
  print.type = 'button';
  print.textContent = 'Print';
  print.addEventListener('click', () => window.print());
  const back = document.createElement('button');
  back.type = 'button';
  back.textContent = 'Back to the lesson';
  back.addEventListener('click', close);
  bar.append(title, print, back);
  page.append(bar);
  for (const [index, step] of lesson.steps.entries()) {
    const figure = document.createElement('figure');
    const image = document.createElement('img');
    image.src = await pictureOf(index + 1);
    image.alt = `step ${index + 1}: ${step.title}`;
    const caption = document.createElement('figcaption');
    const heading = document.createElement('strong');
    setNotation(heading, `${index + 1}. ${step.title}`);
    const text = document.createElement('span');
    setNotation(text, ` ${step.text}`);
    caption.append(heading, text);
    figure.append(image, caption);
    // the step's own figure (a measured plot) under its picture and text
    if (step.figure) figure.append(lessonFigureElement(step.figure, 'lesson-handout__figure'));
    page.append(figure);
  }
  return page;
}
