/** `?` shows the keyboard shortcuts; `?` or Escape hides them. Built from the mode table. */
import { MODES } from '../settings/modes.ts';

export class ShortcutHelp {
  private readonly element = document.createElement('aside');

  constructor(parent: HTMLElement) {
    this.element.className = 'shortcut-help';
    this.element.hidden = true;
    this.element.setAttribute('aria-label', 'keyboard shortcuts');
    const title = document.createElement('h2');
    title.textContent = 'Keyboard shortcuts';
    const list = document.createElement('dl');
    const rows: [string, string][] = [
      ...MODES.map((m): [string, string] => [m.key.toUpperCase(), m.label]),
      ['[ / ]', 'previous / next mode'],
      ['E', 'show or hide the equations'],
      ['F', 'frame: view the model from a 3/4 angle'],
      ['drag, scroll', 'orbit, zoom (touch: one finger, pinch)'],
      ['?', 'show or hide this list'],
    ];
    for (const [key, action] of rows) {
      const term = document.createElement('dt');
      term.textContent = key;
      const description = document.createElement('dd');
      description.textContent = action;
      list.append(term, description);
    }
    this.element.append(title, list);
    parent.append(this.element);
    window.addEventListener('keydown', (event) => {
      const target = event.target as HTMLElement | null;
      if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
      if (event.key === '?') this.element.hidden = !this.element.hidden;
      else if (event.key === 'Escape') this.element.hidden = true;
    });
  }
}
