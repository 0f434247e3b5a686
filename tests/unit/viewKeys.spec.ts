/**
 * The view's keyboard steps (src/ui/viewKeys.ts) and the canvas's text alternative
 * (src/ui/viewDescription.ts), in Node.
 */
import { test, expect } from '@playwright/test';
import { viewKeyAction, ORBIT_STEP_DEGREES, ZOOM_FACTOR, PROBE_STEP_PX, type ViewKeyActions } from '../../src/ui/viewKeys.ts';
import { viewDescription, viewLabel } from '../../src/ui/viewDescription.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import type { Settings } from '../../src/settings/Settings.ts';

function press(key: string, settings: Settings, modifiers: { shiftKey?: boolean; ctrlKey?: boolean; altKey?: boolean } = {}) {
  const patches: Partial<Settings>[] = [];
  const probe: string[] = [];
  const actions: ViewKeyActions = {
    get: () => settings,
    set: (patch) => patches.push(patch),
    probe: { place: () => probe.push('place'), moveBy: (dx, dy) => probe.push(`move ${dx} ${dy}`) },
  };
  const handled = viewKeyAction({ key, shiftKey: false, ctrlKey: false, metaKey: false, altKey: false, ...modifiers }, actions);
  return { handled, patches, probe };
}

const at = (patch: Partial<Settings>): Settings => ({ ...DEFAULT_SETTINGS, ...patch });

test('arrows orbit by a step, wrapping the azimuth and stopping the elevation at ±89', () => {
  expect(press('ArrowLeft', at({ cameraAzimuth: 0 })).patches).toEqual([{ cameraAzimuth: ORBIT_STEP_DEGREES, cameraElevation: 0 }]);
  expect(press('ArrowRight', at({ cameraAzimuth: -178 })).patches[0].cameraAzimuth).toBe(177);
  expect(press('ArrowUp', at({ cameraElevation: 87 })).patches[0].cameraElevation).toBe(89);
  expect(press('ArrowDown', at({ cameraElevation: 10 })).patches[0].cameraElevation).toBe(10 - ORBIT_STEP_DEGREES);
});

test('Shift+arrows move the light, not the camera', () => {
  const { patches } = press('ArrowRight', at({ lightAzimuth: 27, lightElevation: 88 }), { shiftKey: true });
  expect(patches).toEqual([{ lightAzimuth: 27 + ORBIT_STEP_DEGREES, lightElevation: 88 }]);
  expect(press('ArrowUp', at({ lightElevation: 88 }), { shiftKey: true }).patches[0].lightElevation).toBe(90);
});

test('+ and - zoom by a factor within the distance range', () => {
  expect(press('+', at({ cameraDistance: 3.3 })).patches[0].cameraDistance).toBeCloseTo(3.3 / ZOOM_FACTOR, 4);
  expect(press('=', at({ cameraDistance: 3.3 })).patches[0].cameraDistance).toBeCloseTo(3.3 / ZOOM_FACTOR, 4);
  expect(press('-', at({ cameraDistance: 3.3 })).patches[0].cameraDistance).toBeCloseTo(3.3 * ZOOM_FACTOR, 4);
  expect(press('+', at({ cameraDistance: 1.1 })).patches[0].cameraDistance).toBe(1.05);
});

test("P and Enter place the probe, Ctrl+arrows move it (Ctrl+Shift by a pixel); other keys are not the view's", () => {
  expect(press('p', DEFAULT_SETTINGS).probe).toEqual(['place']);
  expect(press('Enter', DEFAULT_SETTINGS).probe).toEqual(['place']);
  expect(press('ArrowUp', DEFAULT_SETTINGS, { ctrlKey: true }).probe).toEqual([`move 0 ${-PROBE_STEP_PX}`]);
  expect(press('ArrowLeft', DEFAULT_SETTINGS, { ctrlKey: true, shiftKey: true }).probe).toEqual(['move -1 0']);
  for (const [key, modifiers] of [
    ['e', {}],
    ['1', {}],
    ['ArrowLeft', { altKey: true }],
    ['+', { ctrlKey: true }],
  ] as const) {
    const result = press(key, DEFAULT_SETTINGS, modifiers);
    expect(result, key).toEqual({ handled: false, patches: [], probe: [] });
  }
});

test('the description names the model, the mode, what the colours mean, the camera and the light', () => {
  const text = viewDescription(DEFAULT_SETTINGS, null);
  expect(text).toContain('the built-in model bumpy');
  expect(text).toContain('Enhanced Blinn-Phong');
  expect(text).toContain('highlights');
  expect(text).toContain(`azimuth ${DEFAULT_SETTINGS.cameraAzimuth}°`);
  const curvature = viewDescription(at({ mode: 'curvature', curvatureRange: 2 }), 'dragon.obj');
  expect(curvature).toContain('the loaded file dragon.obj');
  expect(curvature).toContain('red convex, blue concave');
  expect(curvature).toContain('±2');
  const split = viewDescription(at({ mode: 'enhanced-gooch', compare: 'split' }), null);
  expect(split).toMatch(/left, Gooch: .*right, Enhanced Gooch/);
  expect(viewDescription(at({ compare: 'difference' }), null)).toContain('red where the right is brighter');
  expect(viewLabel(at({ mode: 'toon', model: 'torus' }), null)).toBe('3D view of torus, Toon');
});
