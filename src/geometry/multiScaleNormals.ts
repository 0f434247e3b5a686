/**
 * The normals of exaggerated shading (Rusinkiewicz, Burns & DeCarlo 2006) at several
 * scales: n_i is the normal field smoothed with the app's surface Gaussian (the diffusion
 * of smoothedNormals.ts) of sigma_i = 2^i sigma_0 edge lengths, i = 0 .. count - 1.
 *
 * The scales come from one diffusion run: the variances of successive diffusions add, so
 * scale i + 1 continues from scale i's unnormalised vectors with 2 (sigma_{i+1}^2 - sigma_i^2)
 * more steps; the whole costs what the coarsest scale alone costs (2 sigma_{count-1}^2 steps).
 * Each scale is normalised into its own copy; a sum that cancels falls back to the one-ring
 * normal (as computeSmoothedNormals does), so every result is unit length and finite.
 */
import type { IndexedMesh } from './IndexedMesh.ts';
import { buildVertexAdjacency, type VertexAdjacency } from './vertexAdjacency.ts';
import { computeOneRingNormals } from './vertexNormals.ts';
import { diffuseVertexValues, diffusionStepsForSigma } from './diffuseVertexValues.ts';

/** sigma_i = 2^i sigma_0, i = 0 .. count - 1. */
export function exaggeratedShadingSigmas(sigma0: number, count: number): number[] {
  return Array.from({ length: count }, (_, i) => sigma0 * 2 ** i);
}

export interface MultiScaleOptions {
  adjacency?: VertexAdjacency;
  oneRingNormals?: Float32Array;
  /** Fraction of the diffusion steps done. */
  onProgress?: (fraction: number) => void;
}

/** One Float32Array of count x 3V values: scale i's unit normals at [3 V i, 3 V (i + 1)). */
export function computeMultiScaleNormals(mesh: IndexedMesh, sigmas: readonly number[], options: MultiScaleOptions = {}): Float32Array {
  for (let i = 0; i < sigmas.length; i++) {
    const sigma = sigmas[i];
    if (!(sigma >= 0) || !Number.isFinite(sigma) || (i > 0 && sigma < sigmas[i - 1]))
      throw new RangeError(`computeMultiScaleNormals: sigmas must be finite, >= 0 and increasing, got ${sigmas.join(', ')}`);
  }
  const oneRing = options.oneRingNormals ?? computeOneRingNormals(mesh);
  const adjacency = options.adjacency ?? buildVertexAdjacency(mesh);
  const size = oneRing.length;
  const result = new Float32Array(size * sigmas.length);
  const totalSteps = sigmas.length > 0 ? diffusionStepsForSigma(sigmas[sigmas.length - 1]) : 0;
  let state = oneRing;
  let stepsDone = 0;
  sigmas.forEach((sigma, i) => {
    const steps = diffusionStepsForSigma(sigma) - stepsDone;
    if (steps > 0) {
      const before = stepsDone;
      state = diffuseVertexValues(state, adjacency, steps, (fraction) =>
        options.onProgress?.(totalSteps > 0 ? (before + fraction * steps) / totalSteps : 1),
      );
      stepsDone += steps;
    }
    normaliseInto(state, oneRing, result.subarray(i * size, (i + 1) * size));
  });
  options.onProgress?.(1);
  return result;
}

function normaliseInto(values: Float32Array, fallback: Float32Array, target: Float32Array): void {
  for (let v = 0; v < values.length; v += 3) {
    const [x, y, z] = [values[v], values[v + 1], values[v + 2]];
    const length = Math.sqrt(x * x + y * y + z * z);
    const source = length > 1e-6 ? values : fallback;
    const scale = length > 1e-6 ? 1 / length : 1;
    target[v] = source[v] * scale;
    target[v + 1] = source[v + 1] * scale;
    target[v + 2] = source[v + 2] * scale;
  }
}
