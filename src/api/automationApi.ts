/**
 * `window.shading`: the automation contract used by tests and embedders.
 *   ready()         resolves once the current state has been drawn
 *   get()           the current Settings
 *   set(patch)      validates and applies a patch; resolves after the next frame
 *   frame()         views the model from a 3/4 angle (the panel's "frame", key F); resolves when drawn
 *   snapshot()      PNG data URL of the canvas
 *   measure(kind)   float read-back: 'color', 'curvature', 'position' or 'triangle' (id, view depth / L);
 *                   { analyticCurvature: true } shades a test surface with its closed-form curvature
 *   modelInfo()     vertex and triangle counts, radius, mean edge length
 *   resources()     GPU objects alive now (renderer.info) and the mesh's attributes
 *   probe(x, y)     the pixel probe at a canvas point (CSS px from the top left), also shown in the page
 *   exportPng(scale)     the view as a PNG at 1x, 2x or 4x, the state in its metadata and name
 *   exportFigure(scale, kind)  'styles' (x plain | enhanced) or 'methods' (x built-in models) grid as one PNG
 *   frames()        frames drawn since the page opened, how many of them were still
 *                   (supersampled, once the view rests), and whether the canvas shows one now
 */
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { ProbeReading } from '../app/probeReading.ts';
import type { Settings } from '../settings/Settings.ts';
import { describeValue, validatePatch } from '../settings/validateSettings.ts';
import { FRAME_VIEW } from '../settings/presets.ts';
import type { Measurement } from '../render/shaderVariant.ts';
import type { FloatImage } from '../render/FloatReadback.ts';
import type { ExportResult } from '../export/Exporter.ts';
import type { AttachedUi } from '../ui/attachUi.ts';
import type { FigureCell, FigureKind } from '../export/figureLayout.ts';

/** An export as the API returns it: the PNG (text chunks included) as a data URL. */
export interface ExportedPng {
  fileName: string;
  dataUrl: string;
  width: number;
  height: number;
  requested: { width: number; height: number };
  /** Why the size was reduced below scale x the canvas's CSS size, or null. */
  limitedBy: string | null;
  /** exportFigure only: each mode's picture in the figure. */
  cells?: FigureCell[];
}

export interface ShadingApi {
  ready(): Promise<void>;
  get(): Settings;
  set(patch: Partial<Settings>): Promise<void>;
  frame(): Promise<void>;
  snapshot(): Promise<string>;
  measure(kind: Measurement, width?: number, height?: number, options?: { analyticCurvature?: boolean }): Promise<FloatImage>;
  modelInfo(): ReturnType<ShadingApp['modelInfo']>;
  resources(): ReturnType<ShadingApp['resources']>;
  probe(x: number, y: number): Promise<ProbeReading | null>;
  exportPng(scale?: number): Promise<ExportedPng>;
  exportFigure(scale?: number, kind?: FigureKind): Promise<ExportedPng>;
  frames(): { rendered: number; still: number; showingStill: boolean };
}

declare global {
  interface Window {
    shading: ShadingApi;
  }
}

export function createAutomationApi(
  app: ShadingApp,
  warn: (message: string) => void,
  /** The page's UI (src/ui/attachUi.ts: exports, the pixel probe), loaded on first use. */
  ui: () => Promise<AttachedUi>,
  /** Resolves once an open lesson (a lazy chunk) has caught up with the settings and drawn its step. */
  lessons: () => Promise<void> = () => Promise.resolve(),
): ShadingApi {
  const frames = { rendered: 0, still: 0 };
  // Chromium's DevTools protocol (Playwright's evaluate) holds an awaited promise only weakly:
  // under GC pressure it may report a pending one collected. Each answer is kept until it settles.
  const unsettled = new Set<Promise<unknown>>();
  const kept = <T>(answer: Promise<T>): Promise<T> => {
    unsettled.add(answer);
    const forget = () => void unsettled.delete(answer);
    answer.then(forget, forget);
    return answer;
  };
  app.on('rendered', (still) => {
    frames.rendered++;
    if (still) frames.still++;
  });
  return {
    ready: () => kept(app.ready().then(lessons)),
    get: () => app.get(),
    set: (patch) => kept(app.set(validatePatch(patch, warn)).then(lessons)),
    frame: () => kept(app.set(FRAME_VIEW)),
    snapshot: () => kept(app.snapshot()),
    measure: (kind, width, height, options = {}) => {
      if (kind !== 'color' && kind !== 'curvature' && kind !== 'position' && kind !== 'triangle')
        return Promise.reject(new Error(`measure: unknown kind ${describeValue(kind)}`));
      return kept(app.measure(kind, width, height, { analyticCurvature: options?.analyticCurvature === true }));
    },
    modelInfo: () => app.modelInfo(),
    resources: () => app.resources(),
    probe: (x, y) => {
      if (!Number.isFinite(x) || !Number.isFinite(y))
        return Promise.reject(new Error('probe: x and y must be finite numbers (CSS pixels)'));
      return kept(ui().then((loaded) => loaded.probe(x, y)));
    },
    exportPng: (scale = 1) => kept(ui().then(async (loaded) => exported(await loaded.exporter.png(scale)))),
    exportFigure: (scale = 1, kind: FigureKind = 'styles') => {
      // the figure module loads with the UI: its kinds are checked here without it
      if (kind !== 'styles' && kind !== 'methods')
        return Promise.reject(new Error(`exportFigure: unknown kind ${describeValue(kind)}; use 'styles' or 'methods'`));
      return kept(ui().then(async (loaded) => exported(await loaded.exporter.figure(scale, kind))));
    },
    frames: () => ({ ...frames, showingStill: app.showingStillFrame() }),
  };
}

async function exported({ fileName, blob, width, height, requested, limitedBy, cells }: ExportResult): Promise<ExportedPng> {
  const dataUrl = await new Promise<string>((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(String(reader.result));
    reader.onerror = () => reject(reader.error ?? new Error('could not read the exported PNG'));
    reader.readAsDataURL(blob);
  });
  return { fileName, dataUrl, width, height, requested, limitedBy, ...(cells ? { cells } : {}) };
}
