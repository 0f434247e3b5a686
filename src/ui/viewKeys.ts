/**
 * The view's own keys, while the canvas has focus (WCAG 2.1.1: what the mouse does, the
 * keyboard does too): arrows orbit, + and - zoom, Shift+arrows move the light; P places the
 * pixel probe at the centre (P or Enter again reads it again where it is), Ctrl+arrows move
 * it (Ctrl+Shift: by one pixel). Each step is a settings change, as a drag is, so the URL and panel follow.
 */
import type { Settings } from '../settings/Settings.ts';

/** Degrees per arrow press (orbit and light). */
export const ORBIT_STEP_DEGREES = 5;
/** Distance factor per + or - press. */
export const ZOOM_FACTOR = 1.1;
/** CSS pixels per Ctrl+arrow press of the probe (Ctrl+Shift: 1). */
export const PROBE_STEP_PX = 10;

export interface ViewKeyActions {
  get(): Settings;
  set(patch: Partial<Settings>): void;
  probe: {
    /** Opens the probe at the canvas centre, or reads it again where it is. */
    place(): void;
    moveBy(dx: number, dy: number): void;
  };
}

const ARROWS: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/** An angle in degrees wrapped into [-180, 180]. */
function wrap(degrees: number): number {
  return ((((degrees + 180) % 360) + 360) % 360) - 180;
}

const clamp = (value: number, low: number, high: number) => Math.min(high, Math.max(low, value));

/** The patch or probe action of a key press on the view; false when the key is not the view's. */
export function viewKeyAction(
  event: Pick<KeyboardEvent, 'key' | 'shiftKey' | 'ctrlKey' | 'metaKey' | 'altKey'>,
  actions: ViewKeyActions,
): boolean {
  if (event.metaKey || event.altKey) return false;
  const arrow = ARROWS[event.key];
  if (arrow && event.ctrlKey) {
    const step = event.shiftKey ? 1 : PROBE_STEP_PX;
    actions.probe.moveBy(arrow[0] * step, -arrow[1] * step);
    return true;
  }
  if (event.ctrlKey) return false;
  const s = actions.get();
  if (arrow) {
    const [x, y] = arrow;
    if (event.shiftKey) {
      actions.set({
        lightAzimuth: wrap(s.lightAzimuth + x * ORBIT_STEP_DEGREES),
        lightElevation: clamp(s.lightElevation + y * ORBIT_STEP_DEGREES, -90, 90),
      });
    } else {
      // the left arrow turns the model to the left: the camera goes right around it
      actions.set({
        cameraAzimuth: wrap(s.cameraAzimuth - x * ORBIT_STEP_DEGREES),
        cameraElevation: clamp(s.cameraElevation + y * ORBIT_STEP_DEGREES, -89, 89),
      });
    }
    return true;
  }
  if (event.key === '+' || event.key === '=' || event.key === '-' || event.key === '_') {
    const factor = event.key === '-' || event.key === '_' ? ZOOM_FACTOR : 1 / ZOOM_FACTOR;
    actions.set({ cameraDistance: clamp(Number((s.cameraDistance * factor).toFixed(4)), 1.05, 100) });
    return true;
  }
  if (event.key === 'p' || event.key === 'P' || event.key === 'Enter') {
    actions.probe.place();
    return true;
  }
  return false;
}

export function installViewKeys(canvas: HTMLCanvasElement, actions: ViewKeyActions): void {
  canvas.addEventListener('keydown', (event) => {
    if (viewKeyAction(event, actions)) {
      event.preventDefault();
      event.stopPropagation(); // not also a page shortcut
    }
  });
}
