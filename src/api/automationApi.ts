/**
 * `window.shading`: the automation contract used by tests and embedders.
 *   ready()         resolves once the current state has been drawn
 *   get()           the current Settings
 *   set(patch)      validates and applies a patch; resolves after the next frame
 *   snapshot()      PNG data URL of the canvas
 *   measure(kind)   float read-back of colour or curvature (see FloatReadback)
 *   modelInfo()     vertex and triangle counts, radius, mean edge length
 *   resources()     GPU objects alive now (renderer.info) and the mesh's attributes
 *   probe(x, y)     the pixel probe at a canvas point (CSS px from the top left), also shown in the page
 */
import type { ProbeReading, ShadingApp } from '../app/ShadingApp.ts';
import type { Settings } from '../settings/Settings.ts';
import { validatePatch } from '../settings/validateSettings.ts';
import type { Measurement } from '../render/shaderVariant.ts';
import type { FloatImage } from '../render/FloatReadback.ts';

export interface ShadingApi {
  ready(): Promise<void>;
  get(): Settings;
  set(patch: Partial<Settings>): Promise<void>;
  snapshot(): Promise<string>;
  measure(kind: Measurement, width?: number, height?: number): Promise<FloatImage>;
  modelInfo(): ReturnType<ShadingApp['modelInfo']>;
  resources(): ReturnType<ShadingApp['resources']>;
  probe(x: number, y: number): Promise<ProbeReading | null>;
}

declare global {
  interface Window {
    shading: ShadingApi;
  }
}

export function createAutomationApi(app: ShadingApp, warn: (message: string) => void, ui: { probe?: ShadingApi['probe'] } = {}): ShadingApi {
  return {
    ready: () => app.ready(),
    get: () => app.get(),
    set: (patch) => app.set(validatePatch(patch, warn)),
    snapshot: () => app.snapshot(),
    measure: (kind, width, height) => {
      if (kind !== 'color' && kind !== 'curvature' && kind !== 'position') return Promise.reject(new Error(`measure: unknown kind "${String(kind)}"`));
      return app.measure(kind, width, height);
    },
    modelInfo: () => app.modelInfo(),
    resources: () => app.resources(),
    probe: (x, y) => {
      if (!Number.isFinite(x) || !Number.isFinite(y)) return Promise.reject(new Error('probe: x and y must be finite numbers (CSS pixels)'));
      return ui.probe ? ui.probe(x, y) : app.probe(x, y);
    },
  };
}
