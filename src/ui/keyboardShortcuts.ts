/** Keys: 0-9 and L choose modes as in the seed, M the mask, A the MatCap, R, C and X the peer methods; [ and ] step through all; E shows the equations; F frames the model. */
import { MODES, type ModeId } from '../settings/modes.ts';

export function installKeyboardShortcuts(
  target: Window,
  currentMode: () => ModeId,
  selectMode: (mode: ModeId) => void,
  actions: { toggleEquations?: () => void; frame?: () => void } = {},
): void {
  target.addEventListener('keydown', (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const element = event.target as HTMLElement | null;
    if (element && (element.tagName === 'INPUT' || element.tagName === 'SELECT' || element.tagName === 'TEXTAREA')) return;
    const key = event.key.toLowerCase();
    if (key === 'e' && actions.toggleEquations) {
      actions.toggleEquations();
      return;
    }
    if (key === 'f' && actions.frame) {
      actions.frame();
      return;
    }
    const direct = MODES.find((m) => m.key === key);
    if (direct) {
      selectMode(direct.id);
      return;
    }
    if (key === '[' || key === ']') {
      const index = MODES.findIndex((m) => m.id === currentMode());
      const next = (index + (key === ']' ? 1 : MODES.length - 1)) % MODES.length;
      selectMode(MODES[next].id);
    }
  });
}
