/**
 * The normals of exaggerated shading (Rusinkiewicz, Burns & DeCarlo 2006) at several
 * scales: n_i is the normal field smoothed with the app's surface Gaussian
 * (surfaceGaussian.ts) of sigma_i = 2^i sigma_0, i = 0 .. count - 1.
 *
 * The scales come from one run: Gaussians compose with their variances added, so scale
 * i + 1 continues from scale i's unnormalised vectors with a Gaussian of
 * sqrt(sigma_{i+1}^2 - sigma_i^2); the whole costs about what the coarsest scale alone costs.
 * Each scale is normalised into its own copy; a sum that cancels falls back to the one-ring
 * normal (as computeSmoothedNormals does), so every result is unit length and finite.
 */
import type { IndexedMesh } from './IndexedMesh.ts';
import { buildVertexAdjacency } from './vertexAdjacency.ts';
import { computeOneRingNormals } from './vertexNormals.ts';
import { applySurfaceGaussian, surfaceGaussianOperator, type SurfaceGaussianOperator } from './surfaceGaussian.ts';
import { normaliseOrFallBack } from './smoothedNormals.ts';

/** sigma_i = 2^i sigma_0, i = 0 .. count - 1. */
export function exaggeratedShadingSigmas(sigma0: number, count: number): number[] {
  return Array.from({ length: count }, (_, i) => sigma0 * 2 ** i);
}

export interface MultiScaleOptions {
  operator?: SurfaceGaussianOperator;
  oneRingNormals?: Float32Array;
  /** Fraction done. */
  onProgress?: (fraction: number) => void;
}

/** One Float32Array of count x 3V values: scale i's unit normals at [3 V i, 3 V (i + 1)); sigmas in model units. */
export function computeMultiScaleNormals(mesh: IndexedMesh, sigmas: readonly number[], options: MultiScaleOptions = {}): Float32Array {
  for (let i = 0; i < sigmas.length; i++) {
    const sigma = sigmas[i];
    if (!(sigma >= 0) || !Number.isFinite(sigma) || (i > 0 && sigma < sigmas[i - 1]))
      throw new RangeError(`computeMultiScaleNormals: sigmas must be finite, >= 0 and increasing, got ${sigmas.join(', ')}`);
  }
  const oneRing = options.oneRingNormals ?? computeOneRingNormals(mesh);
  const operator = options.operator ?? surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
  const size = oneRing.length;
  const result = new Float32Array(size * sigmas.length);
  const last = sigmas.length > 0 ? sigmas[sigmas.length - 1] : 0;
  let state = oneRing;
  let reached = 0;
  sigmas.forEach((sigma, i) => {
    if (sigma > reached) {
      const before = reached;
      const step = Math.sqrt(sigma * sigma - reached * reached);
      // progress in variance, which the cost follows roughly
      state = applySurfaceGaussian(
        state,
        operator,
        step,
        (fraction) => options.onProgress?.((before * before + fraction * step * step) / (last * last)),
        state !== oneRing,
      );
      reached = sigma;
    }
    const target = result.subarray(i * size, (i + 1) * size);
    target.set(state);
    normaliseOrFallBack(target, oneRing);
  });
  options.onProgress?.(1);
  return result;
}
