/** `?` shows the keyboard shortcuts (the page's, and the view's while it has focus); `?` or Escape hides them. */
import { MODES } from '../settings/modes.ts';

export class ShortcutHelp {
  private readonly element = document.createElement('aside');

  constructor(parent: HTMLElement) {
    this.element.className = 'shortcut-help';
    this.element.hidden = true;
    this.element.setAttribute('aria-label', 'keyboard shortcuts');
    this.element.tabIndex = 0; // it scrolls on a small screen: the keyboard must reach it
    const title = document.createElement('h2');
    title.textContent = 'Keyboard shortcuts';
    const page: [string, string][] = [
      ...MODES.map((m): [string, string] => [m.key.toUpperCase(), m.label]),
      ['[ / ]', 'previous / next mode'],
      ['E', 'show or hide the equations'],
      ['F', 'frame: view the model from a 3/4 angle'],
      ['drag, scroll', 'orbit, zoom (touch: one finger, pinch)'],
      ['Tab', 'move the focus: the view, the overlays, then the panel'],
      ['?', 'show or hide this list'],
      ['Esc', 'close this list and the probe; leave a lesson'],
      ['PageDown / PageUp', 'in a lesson: next / previous step (→ / ← too, but not on the focused view)'],
      ['Home / End', 'in a lesson: first / last step'],
    ];
    const view: [string, string][] = [
      ['← → ↑ ↓', 'orbit'],
      ['+ / −', 'zoom in / out'],
      ['Shift + arrows', 'move the light'],
      ['P or Enter', 'probe the centre pixel; again: read the probe again'],
      ['Ctrl + arrows', 'move the probe (with Shift: by one pixel)'],
    ];
    const groups = document.createElement('div');
    groups.className = 'shortcut-help__groups';
    groups.append(group('Anywhere', page), group('With the view focused (click it or Tab to it)', view));
    this.element.append(title, groups);
    parent.append(this.element);
    window.addEventListener('keydown', (event) => {
      const target = event.target as HTMLElement | null;
      if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
      if (event.key === '?') this.element.hidden = !this.element.hidden;
      else if (event.key === 'Escape') this.element.hidden = true;
    });
  }
}

function group(heading: string, rows: [string, string][]): HTMLElement {
  const box = document.createElement('div');
  box.className = 'shortcut-help__group';
  const title = document.createElement('h3');
  title.textContent = heading;
  const list = document.createElement('dl');
  for (const [key, action] of rows) {
    const term = document.createElement('dt');
    term.textContent = key;
    const description = document.createElement('dd');
    description.textContent = action;
    list.append(term, description);
  }
  box.append(title, list);
  return box;
}
