/**
 * The lesson's card: the lesson and step titles, a "4 / 9" counter, the step's text, its
 * "try this" prompt, figure and link, back / next, full screen and close. Text nodes only (lesson
 * files are untrusted): inline maths becomes <sub>/<sup> elements, never markup.
 */
import type { Lesson, LessonStep } from './lessonFormat.ts';
import { setNotation } from './setNotation.ts';
import { lessonFigureElement } from './lessonFigureElement.ts';
import { closeButton } from '../ui/closeButton.ts';
import './lesson.css';

export interface LessonPanelActions {
  go(step: number): void;
  close(): void;
  handout(): void;
}

export class LessonPanel {
  readonly element = document.createElement('section');
  private readonly name = document.createElement('p');
  private readonly counter = document.createElement('span');
  private readonly title = document.createElement('h2');
  private readonly text = document.createElement('p');
  private readonly tryThis = document.createElement('p');
  private readonly link = document.createElement('a');
  /** The step's figure; replaced for each step, so an old image's load or error never reaches a new step. */
  private figure: HTMLElement = document.createElement('figure');
  private readonly back = button('‹ Back', 'previous step (Left, Page Up)');
  private readonly next = button('Next ›', 'next step (Right, Page Down)');
  private readonly fullScreen = button('Full screen', 'show the page on the whole screen');
  private readonly print = button('Print lesson', "every step's picture and text on one printable page");
  private step = 1;

  constructor(
    parent: HTMLElement,
    private readonly lesson: Lesson,
    actions: LessonPanelActions,
    navigation: boolean,
  ) {
    this.element.className = 'lesson';
    this.element.tabIndex = -1; // the keys work while it has focus; it takes focus when opened
    this.element.setAttribute('aria-label', `lesson: ${lesson.title}`);
    this.name.className = 'lesson__name';
    this.name.textContent = lesson.title;
    this.counter.className = 'lesson__counter';
    this.counter.setAttribute('aria-live', 'polite');
    this.title.className = 'lesson__title';
    this.text.className = 'lesson__text';
    this.tryThis.className = 'lesson__try';
    this.link.className = 'lesson__link';
    this.link.target = '_blank';
    this.link.rel = 'noopener';
    const bar = document.createElement('div');
    bar.className = 'lesson__bar';
    this.back.addEventListener('click', () => actions.go(this.step - 1));
    this.next.addEventListener('click', () => actions.go(this.step + 1));
    this.fullScreen.addEventListener('click', () => void toggleFullScreen());
    this.print.addEventListener('click', actions.handout);
    this.print.classList.add('lesson__print');
    this.fullScreen.hidden = !document.fullscreenEnabled;
    this.fullScreen.classList.add('lesson__fullscreen');
    document.addEventListener('fullscreenchange', () => {
      this.fullScreen.textContent = document.fullscreenElement ? 'Exit full screen' : 'Full screen';
    });
    const close = closeButton('leave the lesson (Esc); the picture stays', actions.close);
    bar.append(this.name, this.counter, this.back, this.next, this.fullScreen, this.print, close);
    // driven by a host page (lessonNav=0): its own buttons go, the counter stays
    for (const element of [this.back, this.next, close]) element.hidden ||= !navigation;
    this.figure.hidden = true;
    // the texts in one box: beside the figure on a wide screen, above it on a narrow one (lesson.css)
    const body = document.createElement('div');
    body.className = 'lesson__body';
    body.append(this.title, this.text, this.tryThis, this.link);
    this.element.append(bar, body, this.figure);
    parent.prepend(this.element);
  }

  show(step: number): void {
    this.step = step;
    const shown: LessonStep = this.lesson.steps[step - 1];
    const count = this.lesson.steps.length;
    this.counter.textContent = `${step} / ${count}`;
    this.element.dataset.step = String(step);
    setNotation(this.title, shown.title);
    setNotation(this.text, shown.text);
    this.tryThis.hidden = shown.tryThis === null;
    if (shown.tryThis !== null) setNotation(this.tryThis, `Try this: ${shown.tryThis}`);
    const figure = shown.figure ? lessonFigureElement(shown.figure, 'lesson__figure') : document.createElement('figure');
    figure.hidden = shown.figure === null;
    this.figure.replaceWith(figure);
    this.figure = figure;
    this.link.hidden = shown.link === null;
    if (shown.link) {
      this.link.textContent = shown.link.label;
      this.link.href = shown.link.href;
    }
    this.back.disabled = step <= 1;
    this.next.disabled = step >= count;
  }

  remove(): void {
    this.element.remove();
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
  }
}

function button(label: string, help: string): HTMLButtonElement {
  const element = document.createElement('button');
  element.type = 'button';
  element.className = 'lesson__button';
  element.textContent = label;
  element.title = help;
  return element;
}

async function toggleFullScreen(): Promise<void> {
  try {
    if (document.fullscreenElement) await document.exitFullscreen();
    else await document.documentElement.requestFullscreen();
  } catch {
    // refused by the browser (an iframe without allow="fullscreen"): the button does nothing
  }
}
