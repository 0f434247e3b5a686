/**
 * Per-vertex mean curvatures of the shown mesh, asked of the geometry Worker on first need
 * and kept while their inputs stay the same:
 * - K(n) of the shading normals, once per mesh;
 * - K(n_s) of each side's smoothed normals (the vertex estimator's n' = (1 + lambda) K(n) - lambda K(n_s));
 * - K(n'_v) of each side's sharpened vertex normals normalize(n + lambda (n - n_s)) (vertex-exact).
 * An entry is keyed by the normal arrays it was computed from (a new sigma brings a new
 * array) and lambda; two sides with the same inputs share one entry. While new inputs are
 * computed, the previous values are still returned, so dragging sigma or lambda never falls
 * back to another estimator for a frame; the app's ready() waits for the fresh ones.
 */
import type { CompareSide } from '../settings/compareSides.ts';
import { GeometryWorkerClient, SupersededError } from './GeometryWorkerClient.ts';

type Kind = 'shading' | 'smoothed' | 'sharpened';

interface Entry {
  source: Float32Array;
  lambda: number;
  /** The values for these inputs once `fresh`; until then the previous inputs' values, if any. */
  values: Float32Array | null;
  fresh: boolean;
}

export interface VertexCurvatureEvents {
  /** New values arrived: the variants that waited for them can be drawn. */
  arrived(): void;
  failed(message: string): void;
  /** Work the app's ready() must wait for. */
  track(work: Promise<unknown>): void;
}

export class VertexCurvatureCache {
  private readonly entries = new Map<string, Entry>();
  /** Worker time of the last K(n), in ms (NaN before the first). */
  shadingMilliseconds = NaN;
  /** Worker time of the last K(n_s) or K(n'_v), in ms (NaN before the first). */
  sharpeningMilliseconds = NaN;

  constructor(
    private readonly worker: GeometryWorkerClient,
    private readonly events: VertexCurvatureEvents,
  ) {}

  /** A new mesh: nothing computed so far applies. */
  reset(): void {
    this.entries.clear();
    this.shadingMilliseconds = this.sharpeningMilliseconds = NaN;
  }

  /** K(n), or null until it is first computed. */
  ofShadingNormals(shadingNormals: Float32Array): Float32Array | null {
    return this.lookup('shading', 'right', shadingNormals, 0, () => this.worker.vertexCurvature());
  }

  /** K(n_s) of a side's smoothed normals, or null until first computed. */
  ofSmoothedNormals(side: CompareSide, smoothedNormals: Float32Array): Float32Array | null {
    return this.lookup('smoothed', side, smoothedNormals, 0, () => this.worker.vertexCurvature(smoothedNormals, `smoothed-${side}`));
  }

  /** K(n'_v) of the sharpened vertex normals, or null until first computed. */
  ofSharpenedNormals(side: CompareSide, shadingNormals: Float32Array, smoothedNormals: Float32Array, lambda: number): Float32Array | null {
    return this.lookup('sharpened', side, smoothedNormals, lambda, () =>
      this.worker.vertexCurvature(sharpenedVertexNormals(shadingNormals, smoothedNormals, lambda), `sharpened-${side}`),
    );
  }

  private lookup(
    kind: Kind,
    side: CompareSide,
    source: Float32Array,
    lambda: number,
    compute: () => Promise<{ curvature: Float32Array; milliseconds: number }>,
  ): Float32Array | null {
    const key = `${kind}:${side}`;
    const matches = (entry: Entry | undefined): boolean => entry !== undefined && entry.source === source && entry.lambda === lambda;
    const own = this.entries.get(key);
    if (own && matches(own)) return own.values;
    const other = this.entries.get(`${kind}:${side === 'left' ? 'right' : 'left'}`);
    if (other && matches(other)) {
      this.entries.set(key, other);
      return other.values;
    }
    const entry: Entry = { source, lambda, values: own?.values ?? null, fresh: false };
    this.entries.set(key, entry);
    this.events.track(
      compute().then(
        ({ curvature, milliseconds }) => {
          if (kind === 'shading') this.shadingMilliseconds = milliseconds;
          else this.sharpeningMilliseconds = milliseconds;
          entry.values = curvature;
          entry.fresh = true;
          if ([...this.entries.values()].includes(entry)) this.events.arrived();
        },
        (error: unknown) => {
          if (this.entries.get(key) === entry) this.entries.delete(key); // asked again on next need
          if (!(error instanceof SupersededError))
            this.events.failed(`Could not compute the vertex curvature: ${error instanceof Error ? error.message : String(error)}`);
        },
      ),
    );
    return entry.values;
  }
}

/** normalize(n + lambda (n - n_s)) per vertex; where the sum vanishes n is kept, as the shader does. */
export function sharpenedVertexNormals(shadingNormals: Float32Array, smoothedNormals: Float32Array, lambda: number): Float32Array {
  const sharpened = new Float32Array(shadingNormals.length);
  for (let i = 0; i < shadingNormals.length; i += 3) {
    let x = shadingNormals[i] + lambda * (shadingNormals[i] - smoothedNormals[i]);
    let y = shadingNormals[i + 1] + lambda * (shadingNormals[i + 1] - smoothedNormals[i + 1]);
    let z = shadingNormals[i + 2] + lambda * (shadingNormals[i + 2] - smoothedNormals[i + 2]);
    const length = Math.hypot(x, y, z);
    if (length > 1e-5 * (1 + Math.abs(lambda))) {
      x /= length;
      y /= length;
      z /= length;
    } else {
      [x, y, z] = [shadingNormals[i], shadingNormals[i + 1], shadingNormals[i + 2]];
    }
    sharpened[i] = x;
    sharpened[i + 1] = y;
    sharpened[i + 2] = z;
  }
  return sharpened;
}
