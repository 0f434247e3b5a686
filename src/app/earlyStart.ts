/**
 * The geometry Worker and the first model's preparation, started by the entry module
 * before three.js and the viewer have loaded (issue 14): the Worker welds and smooths
 * while the main thread fetches, parses and sets up the renderer. The viewer then takes
 * over the Worker and, if it still wants the same model, the running preparation, with
 * the progress and the unsmoothed mesh that arrived before it existed.
 */
import { GeometryWorkerClient, type Curvatures } from '../workers/GeometryWorkerClient.ts';
import type { ModelId, Settings } from '../settings/Settings.ts';
import { shaderVariant } from '../render/shaderVariant.ts';
import type { CreaseSetting } from '../geometry/creaseChoice.ts';
import type { PreparedGeometry, UnsmoothedGeometry } from '../workers/geometryProtocol.ts';
import type { SmoothingSetting } from '../settings/smoothing.ts';

interface Listeners {
  progress: (stage: string, fraction: number) => void;
  unsmoothed: (geometry: UnsmoothedGeometry) => void;
}

interface EarlyPreparation {
  key: string;
  prepared: Promise<PreparedGeometry>;
  lastProgress: [string, number] | null;
  unsmoothed: UnsmoothedGeometry | null;
  listeners: Listeners | null;
}

let earlyWorker: GeometryWorkerClient | null = null;
let early: EarlyPreparation | null = null;
const keyOf = (model: ModelId, tessellation: number, smoothing: SmoothingSetting, creases: CreaseSetting, curvatures: Curvatures) =>
  JSON.stringify([
    model,
    tessellation,
    smoothing.sigma,
    smoothing.detailSigma,
    creases.mode,
    creases.angleDegrees,
    curvatures.shading,
    curvatures.smoothed,
  ]);

/**
 * The curvatures the Worker computes right after preparing a mesh for these settings, when
 * the mode draws with the vertex estimator: K(n) where the variant reads it, and the pairs
 * of K(n_s) for its n' (its first frame needs them).
 */
export function curvaturesFor(settings: Settings): Curvatures {
  const variant = shaderVariant(settings);
  return { shading: variant.readsShadingCurvature, smoothed: variant.needsVertexCurvature && variant.sharpeningCurvature === 'smoothed' };
}

/** Starts the Worker and the preparation of a built-in model now. */
export function startGeometryEarly(
  model: ModelId,
  tessellation: number,
  smoothing: SmoothingSetting,
  creases: CreaseSetting,
  curvatures: Curvatures,
): void {
  earlyWorker = new GeometryWorkerClient();
  const preparation: EarlyPreparation = {
    key: keyOf(model, tessellation, smoothing, creases, curvatures),
    prepared: null!,
    lastProgress: null,
    unsmoothed: null,
    listeners: null,
  };
  preparation.prepared = earlyWorker.prepareBuiltin(
    model,
    tessellation,
    smoothing,
    creases,
    (stage, fraction) => {
      preparation.lastProgress = [stage, fraction];
      preparation.listeners?.progress(stage, fraction);
    },
    (geometry) => {
      preparation.unsmoothed = geometry;
      preparation.listeners?.unsmoothed(geometry);
    },
    curvatures,
  );
  preparation.prepared.catch(() => undefined); // the viewer reports failures when it takes it over
  early = preparation;
}

/** The Worker started early, once; null when none was (the viewer then makes its own). */
export function takeEarlyWorker(): GeometryWorkerClient | null {
  const worker = earlyWorker;
  earlyWorker = null;
  return worker;
}

/**
 * The early preparation if it is of this model, once, with its listeners attached (what
 * already arrived is replayed); else null.
 */
export function takeEarlyPreparation(
  model: ModelId,
  tessellation: number,
  smoothing: SmoothingSetting,
  creases: CreaseSetting,
  curvatures: Curvatures,
  listeners: Listeners,
): Promise<PreparedGeometry> | null {
  const preparation = early;
  early = null;
  if (!preparation || preparation.key !== keyOf(model, tessellation, smoothing, creases, curvatures)) return null;
  preparation.listeners = listeners;
  if (preparation.lastProgress) listeners.progress(...preparation.lastProgress);
  if (preparation.unsmoothed) listeners.unsmoothed(preparation.unsmoothed);
  return preparation.prepared;
}
