/**
 * The smoothed normal n_s of the paper's Eq. 5: the normal field convolved with a Gaussian
 * of width sigma measured on the surface, sigma in units of the mesh's mean edge length.
 *
 * The surface Gaussian is realised as heat diffusion (see diffuseVertexValues.ts):
 *   x⁰_i     = one-ring normal of vertex i (normalize(sum of unit face normals))
 *   x^{s+1}_i = (1 - t_s) x^s_i + t_s · mean_{j in N(i)} x^s_j
 *   n_s,i    = normalize(x^K_i)
 * with K = 2·sigma² steps in total (floor(K) steps with t = 1, one with t = frac(K)):
 * one full step on a regular triangulation has per-axis variance e²/2, and variances add,
 * so K steps give variance sigma²·e². The vectors stay unnormalised during the iteration
 * (a linear filter, like a convolution) and are normalised once at the end.
 * sigma = 0 returns the one-ring normals exactly, the seed student's smoothed normal.
 * A sum that cancels to (near) zero falls back to the one-ring normal of that vertex, so
 * the result is always unit length and never NaN.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { buildVertexAdjacency, type VertexAdjacency } from './vertexAdjacency.ts';
import { computeOneRingNormals } from './vertexNormals.ts';
import { diffuseVertexValues, diffusionStepsForSigma } from './diffuseVertexValues.ts';

export interface SmoothedNormalOptions {
  /** Reuse a one-ring adjacency already built for this mesh. */
  adjacency?: VertexAdjacency;
  /** Reuse computeOneRingNormals(mesh) already computed for this mesh. */
  oneRingNormals?: Float32Array;
  /** Called after each diffusion step with the fraction done (ends with 1). */
  onProgress?: (fraction: number) => void;
  /**
   * The diffusion may overwrite `oneRingNormals` (one array fewer); a vertex whose sum
   * cancels then falls back to its normal in `fallbackNormals` instead of its one-ring normal.
   */
  consumeOneRingNormals?: { fallbackNormals: Float32Array };
}

export function computeSmoothedNormals(mesh: IndexedMesh, sigmaInEdgeLengths: number, options: SmoothedNormalOptions = {}): Float32Array {
  if (!(sigmaInEdgeLengths >= 0) || !Number.isFinite(sigmaInEdgeLengths)) {
    throw new RangeError(`computeSmoothedNormals: sigma must be a finite number >= 0, got ${sigmaInEdgeLengths}`);
  }
  const oneRingNormals = options.oneRingNormals ?? computeOneRingNormals(mesh);
  const consumed = options.consumeOneRingNormals;
  const steps = diffusionStepsForSigma(sigmaInEdgeLengths);
  if (steps === 0) {
    options.onProgress?.(1);
    return consumed ? oneRingNormals : oneRingNormals.slice();
  }
  const adjacency = options.adjacency ?? buildVertexAdjacency(mesh);
  const diffused = diffuseVertexValues(oneRingNormals, adjacency, steps, options.onProgress, consumed !== undefined);
  const fallback = consumed ? consumed.fallbackNormals : oneRingNormals;

  for (let v = 0; v < diffused.length; v += 3) {
    const x = diffused[v],
      y = diffused[v + 1],
      z = diffused[v + 2];
    const length = Math.sqrt(x * x + y * y + z * z);
    if (length > 1e-6) {
      diffused[v] = x / length;
      diffused[v + 1] = y / length;
      diffused[v + 2] = z / length;
    } else {
      diffused[v] = fallback[v];
      diffused[v + 1] = fallback[v + 1];
      diffused[v + 2] = fallback[v + 2];
    }
  }
  return diffused;
}
