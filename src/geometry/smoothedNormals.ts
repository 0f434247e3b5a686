/**
 * The smoothed normal n_s of the paper's Eq. 5: the normal field convolved with a Gaussian
 * of width sigma on the surface, sigma in model units (surfaceGaussian.ts):
 *   n_s = normalize(G_sigma * x),  x = the one-ring normals (normalize(sum of unit face normals)).
 * sigma = 0 returns the one-ring normals exactly, the seed student's smoothed normal.
 *
 * The detail floor (issue 24): unsharp masking amplifies everything finer than sigma, a
 * scan's noise included. With detailSigma > 0 the mask becomes the band n_d - n_s, where
 * n_d = normalize(G_detailSigma * n) is n with the finest detail smoothed away. The app's
 * shader forms the mask as n - (its smoothed normal), so the smoothed normal handed on is
 *   normalize(n - n_d + n_s),
 * whose mask n - that is n_d - n_s up to the normalisation; every consumer of n_s (the
 * shaders, the vertex curvature K(n_s), the probe) then takes the band without knowing it.
 * A sum that cancels to (near) zero falls back (to the one-ring normal, or n_s), so the
 * result is always unit length and never NaN.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { buildVertexAdjacency, type VertexAdjacency } from './vertexAdjacency.ts';
import { computeOneRingNormals, computeShadingNormals } from './vertexNormals.ts';
import { applySurfaceGaussian, releaseCoarseLevel, surfaceGaussianOperator, type SurfaceGaussianOperator } from './surfaceGaussian.ts';
import { releaseBuffers } from './releaseBuffers.ts';

/** The two Gaussian widths of the enhancement, in model units (lengths). */
export interface SmoothingWidths {
  sigma: number;
  /** The detail floor sigma_0: 0 leaves the mask n - n_s as the paper has it. */
  detailSigma: number;
}

export interface SmoothedNormalOptions {
  /** Reuse a one-ring adjacency already built for this mesh. */
  adjacency?: VertexAdjacency;
  /** Reuse the surface Gaussian's operator of this mesh. */
  operator?: SurfaceGaussianOperator;
  /** Reuse computeOneRingNormals(mesh) already computed for this mesh. */
  oneRingNormals?: Float32Array;
  /** Reuse computeShadingNormals(mesh) (only read with a detail floor). */
  shadingNormals?: Float32Array;
  /** Called with the fraction done (ends with 1). */
  onProgress?: (fraction: number) => void;
  /** Takes n_d of a detail floor (the vertex curvature of the band reads it); it is freed otherwise. */
  onDetailNormals?: (detailNormals: Float32Array) => void;
  /** n_d of this floor, made before (a new sigma keeps the floor): used, not computed, and left alone. */
  detailNormals?: Float32Array;
  /**
   * The smoothing may overwrite `oneRingNormals` (one array fewer); a vertex whose sum
   * cancels then falls back to its normal in `fallbackNormals` instead of its one-ring normal.
   */
  consumeOneRingNormals?: { fallbackNormals: Float32Array };
  /** The operator is not kept: its coarse grid is freed before the detail floor runs (10 MB on 1M vertices). */
  operatorNotKept?: boolean;
}

export function computeSmoothedNormals(mesh: IndexedMesh, widths: SmoothingWidths, options: SmoothedNormalOptions = {}): Float32Array {
  for (const [name, width] of Object.entries(widths))
    if (!(width >= 0) || !Number.isFinite(width))
      throw new RangeError(`computeSmoothedNormals: ${name} must be a finite number >= 0, got ${width}`);
  const oneRingNormals = options.oneRingNormals ?? computeOneRingNormals(mesh);
  const consumed = options.consumeOneRingNormals;
  if (widths.sigma === 0 && widths.detailSigma === 0) {
    options.onProgress?.(1);
    return consumed ? oneRingNormals : oneRingNormals.slice();
  }
  const operator = options.operator ?? surfaceGaussianOperator(mesh.positions, options.adjacency ?? buildVertexAdjacency(mesh));
  const detail = widths.detailSigma > 0;
  // the detail floor's smoothing is narrow and cheap: a tenth of the bar
  const share = detail ? 0.9 : 1;
  const smoothed = applySurfaceGaussian(
    oneRingNormals,
    operator,
    widths.sigma,
    (f) => options.onProgress?.(share * f),
    consumed !== undefined,
  );
  normaliseOrFallBack(smoothed, consumed ? consumed.fallbackNormals : oneRingNormals);
  if (!detail) return smoothed;
  if (options.operatorNotKept) releaseCoarseLevel(operator);

  const shadingNormals = options.shadingNormals ?? computeShadingNormals(mesh);
  if (options.detailNormals) {
    toBandSmoothedNormals(smoothed, shadingNormals, options.detailNormals);
    options.onProgress?.(1);
    return smoothed;
  }
  const detailNormals = computeDetailNormals(shadingNormals, operator, widths.detailSigma, (f) =>
    options.onProgress?.(share + (1 - share) * f),
  );
  toBandSmoothedNormals(smoothed, shadingNormals, detailNormals);
  if (options.onDetailNormals) options.onDetailNormals(detailNormals);
  else releaseBuffers(detailNormals);
  return smoothed;
}

/** n_s becomes normalize(n - n_d + n_s) in place; a sum that cancels keeps n_s. */
function toBandSmoothedNormals(smoothed: Float32Array, shadingNormals: Float32Array, detailNormals: Float32Array): void {
  for (let v = 0; v < smoothed.length; v += 3) {
    const x = shadingNormals[v] - detailNormals[v] + smoothed[v],
      y = shadingNormals[v + 1] - detailNormals[v + 1] + smoothed[v + 1],
      z = shadingNormals[v + 2] - detailNormals[v + 2] + smoothed[v + 2];
    const length = Math.sqrt(x * x + y * y + z * z);
    if (!(length > 1e-6)) continue;
    smoothed[v] = x / length;
    smoothed[v + 1] = y / length;
    smoothed[v + 2] = z / length;
  }
}

/** n_d = normalize(G_detailSigma * n): n with the detail finer than the floor smoothed away. */
export function computeDetailNormals(
  shadingNormals: Float32Array,
  operator: SurfaceGaussianOperator,
  detailSigma: number,
  onProgress?: (fraction: number) => void,
): Float32Array {
  const detailNormals = applySurfaceGaussian(shadingNormals, operator, detailSigma, onProgress);
  normaliseOrFallBack(detailNormals, shadingNormals);
  return detailNormals;
}

/** Normalises xyz triples in place; a (near) zero one takes the fallback's. */
export function normaliseOrFallBack(values: Float32Array, fallback: Float32Array): void {
  for (let v = 0; v < values.length; v += 3) {
    const x = values[v],
      y = values[v + 1],
      z = values[v + 2];
    const length = Math.sqrt(x * x + y * y + z * z);
    if (length > 1e-6) {
      values[v] = x / length;
      values[v + 1] = y / length;
      values[v + 2] = z / length;
    } else {
      values[v] = fallback[v];
      values[v + 1] = fallback[v + 1];
      values[v + 2] = fallback[v + 2];
    }
  }
}
