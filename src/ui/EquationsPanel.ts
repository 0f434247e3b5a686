/**
 * The "equations" overlay: the current mode's formula with the live parameter values
 * (text from equationText.ts). Opened and folded by its header button, the panel's
 * "equations (E)" or the E key; in an embed it starts hidden, so the figure shows only the
 * canvas. Text nodes only, no markup.
 */
import type { Settings } from '../settings/Settings.ts';
import type { CompareSide } from '../settings/compareSides.ts';
import { equationsFor, type EquationLine } from './equationText.ts';
import type { Sheet } from './narrowScreen.ts';

export class EquationsPanel implements Sheet {
  readonly element = document.createElement('section');
  private readonly header = document.createElement('button');
  private readonly body = document.createElement('div');
  private readonly title = document.createElement('h2');
  private readonly list = document.createElement('ol');
  private readonly notes = document.createElement('ul');
  private readonly openListeners: (() => void)[] = [];
  private side: CompareSide = 'right';
  private latest: Settings;
  /** A lesson step's term: the lines that hold it are marked. */
  private term: string | null = null;

  /** hidden: the whole panel starts hidden (embeds: only the canvas); else it starts folded to its button. */
  constructor(
    parent: HTMLElement,
    initial: Settings,
    private readonly options: { hidden: boolean },
  ) {
    this.latest = initial;
    this.element.className = 'equations-panel';
    this.element.setAttribute('aria-label', 'equations of the current mode');
    this.header.type = 'button';
    this.header.className = 'equations-panel__toggle';
    this.header.textContent = 'Equations';
    this.header.title = 'Show or hide the formula of the current mode (E)';
    this.header.addEventListener('click', () => this.setOpen(this.body.hidden));
    this.body.className = 'equations-panel__body';
    this.notes.className = 'equations-panel__notes';
    this.body.append(this.title, this.list, this.notes);
    this.element.append(this.header, this.body);
    parent.append(this.element);
    this.element.hidden = options.hidden;
    // Folded to its button: the model comes first; the button, the panel's "equations (E)" or E opens it.
    this.setOpen(false);
    this.update(initial);
  }

  get open(): boolean {
    return !this.element.hidden && !this.body.hidden;
  }

  /** The E key: open it, or put it away (in an embed, away means hidden entirely). */
  toggle(): void {
    if (this.open) {
      this.setOpen(false);
      if (this.options.hidden) this.element.hidden = true;
    } else {
      this.element.hidden = false;
      this.setOpen(true);
    }
  }

  onOpen(listener: () => void): void {
    this.openListeners.push(listener);
  }

  close(): void {
    if (this.open) this.toggle();
  }

  /** The comparison side whose values are shown (the panel's "edit side"). */
  showSide(side: CompareSide): void {
    this.side = side;
    this.update(this.latest);
  }

  update(settings: Settings): void {
    this.latest = settings;
    const equations = equationsFor(settings, this.side);
    this.title.textContent = equations.title;
    this.list.replaceChildren(...equations.lines.map((line) => lineElement(line)));
    const term = this.term;
    for (const item of this.list.children) item.classList.toggle('equation-highlight', term !== null && item.textContent.includes(term));
    this.notes.replaceChildren(
      ...equations.notes.map((note) => {
        const item = document.createElement('li');
        item.textContent = note;
        return item;
      }),
    );
    this.notes.hidden = equations.notes.length === 0;
  }

  /** Marks the lines holding `term` (a lesson step's), or none. */
  highlight(term: string | null): void {
    this.term = term;
    this.update(this.latest);
    this.list.querySelector('.equation-highlight')?.scrollIntoView({ block: 'nearest' });
  }

  private setOpen(open: boolean): void {
    const opening = open && this.body.hidden;
    this.body.hidden = !open;
    this.header.setAttribute('aria-expanded', String(open));
    this.header.classList.toggle('equations-panel__toggle--open', open);
    if (opening && !this.element.hidden) for (const listener of this.openListeners) listener();
  }
}

function lineElement(line: EquationLine): HTMLLIElement {
  const item = document.createElement('li');
  for (const segment of line) {
    if (typeof segment === 'string') {
      item.append(segment);
    } else {
      const element = document.createElement('sub' in segment ? 'sub' : 'sup');
      element.textContent = 'sub' in segment ? segment.sub : segment.sup;
      item.append(element);
    }
  }
  return item;
}
