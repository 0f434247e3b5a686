/**
 * A step's figure (lessonFormat.ts checked its src) as a <figure>: the image with its alt
 * text, linked to itself so that a keyboard or a tap opens it full size, and its caption.
 * The address only ever becomes the src of an <img> and the href of that link, never markup;
 * an image that does not load says so in the page, naming the address.
 */
import type { LessonStep } from './lessonFormat.ts';
import { setNotation } from './setNotation.ts';

export function lessonFigureElement(figure: NonNullable<LessonStep['figure']>, className: string): HTMLElement {
  const element = document.createElement('figure');
  element.className = className;
  const link = document.createElement('a');
  link.href = figure.src;
  link.target = '_blank';
  link.rel = 'noopener noreferrer';
  link.title = 'open the figure full size';
  const image = document.createElement('img');
  image.alt = figure.alt;
  image.referrerPolicy = 'no-referrer';
  image.decoding = 'async';
  image.src = figure.src;
  const problem = document.createElement('p');
  problem.className = `${className}-problem`;
  problem.hidden = true;
  image.addEventListener('error', () => {
    problem.hidden = false;
    problem.textContent = `The figure ${figure.src} could not be loaded: ${figure.alt}`;
    console.warn(`[shading] the lesson's figure ${figure.src} could not be loaded`);
  });
  link.append(image);
  element.append(link, problem);
  if (figure.caption !== null) {
    const caption = document.createElement('figcaption');
    setNotation(caption, figure.caption);
    element.append(caption);
  }
  return element;
}
