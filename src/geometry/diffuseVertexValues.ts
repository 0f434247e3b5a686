/**
 * Heat diffusion of per-vertex values over the one-ring graph, the discrete surface
 * Gaussian behind the smoothed normal.
 *
 * One step with weight t:   x_i <- (1 - t) x_i + t * mean_{j in N(i)} x_j
 * (uniform neighbour weights). On a regular triangulation with edge length e, a full step
 * (t = 1) spreads a delta over the 6 ring neighbours, a kernel with per-axis variance
 * e²/2; a partial step has variance t·e²/2. Variances of successive convolutions add, so
 * `steps` = k gives variance k·e²/2 per axis, i.e. a Gaussian of sigma = sqrt(k/2) edge
 * lengths (diffusionStepsForSigma inverts this: k = 2·sigma²). A fractional k is done as
 * floor(k) full steps and one partial step of weight frac(k).
 *
 * Because the weights are uniform, the width is measured in local edge lengths: on a mesh
 * with uneven sampling the kernel is narrower (in model units) where edges are short.
 */

import type { VertexAdjacency } from './vertexAdjacency.ts';
import { releaseBuffers } from './releaseBuffers.ts';

/** Number of diffusion steps that realises a Gaussian of width sigma (in edge lengths). */
export function diffusionStepsForSigma(sigmaInEdgeLengths: number): number {
  return 2 * sigmaInEdgeLengths * sigmaInEdgeLengths;
}

/**
 * Diffuses `values` (xyz per vertex: the app diffuses normals only, and one loop for three
 * components keeps the Worker's code small) by `steps` steps (may be fractional).
 * Returns a new array and leaves the input alone, unless `consumeInput`: then the input is
 * one half of the double buffer (one array fewer: 12 MB on a 1M-vertex mesh) and may be
 * what is returned. Vertices without neighbours keep their value. Calls
 * onProgress(done / total) after each step.
 */
export function diffuseVertexValues(
  values: Float32Array,
  adjacency: VertexAdjacency,
  steps: number,
  onProgress?: (fraction: number) => void,
  consumeInput = false,
): Float32Array {
  if (!(steps >= 0) || !Number.isFinite(steps)) {
    throw new RangeError(`diffuseVertexValues: steps must be a finite number >= 0, got ${steps}`);
  }
  const vertexCount = adjacency.degree.length;
  if (values.length !== vertexCount * 3) {
    throw new Error(`diffuseVertexValues: ${values.length} values for ${vertexCount} vertices × 3`);
  }

  const fullSteps = Math.floor(steps);
  const partialWeight = steps - fullSteps;
  const stepWeights: number[] = new Array<number>(fullSteps).fill(1);
  if (partialWeight > 0) stepWeights.push(partialWeight);

  // Double buffering: each step reads only the previous step's values.
  let current: Float32Array = consumeInput ? values : values.slice();
  let next: Float32Array = new Float32Array(stepWeights.length > 0 ? values.length : 0);
  for (let s = 0; s < stepWeights.length; s++) {
    diffuseStep(current, next, adjacency, stepWeights[s]);
    const previous = current;
    current = next;
    next = previous;
    onProgress?.((s + 1) / stepWeights.length);
  }
  if (stepWeights.length === 0) onProgress?.(1);
  releaseBuffers(next); // the other half of the double buffer: never an input the caller keeps
  return current;
}

/** target[v] += sign * source[w] for each (v, w) pair (sign ±1: exact, as += or -=). */
function addPairs(pairs: Uint32Array, sign: 1 | -1, source: Float32Array, target: Float32Array): void {
  for (let p = 0; p < pairs.length; p += 2) {
    const v3 = 3 * pairs[p],
      w3 = 3 * pairs[p + 1];
    target[v3] += sign * source[w3];
    target[v3 + 1] += sign * source[w3 + 1];
    target[v3 + 2] += sign * source[w3 + 2];
  }
}

/**
 * One step, unrolled because this is the hot loop of normal smoothing. The
 * neighbour sums are gathered into `target` by walking the triangles (each corner's link to
 * the next corner, without a branch: a degenerate face's link to itself is one of the
 * `repeated` taken off after), corrected, then turned into the step's values in place.
 */
function diffuseStep(source: Float32Array, target: Float32Array, adjacency: VertexAdjacency, weight: number): void {
  const { indices, degree, added, repeated } = adjacency;
  target.fill(0);
  for (let c = 0; c < indices.length; c += 3) {
    const a = indices[c],
      b = indices[c + 1],
      d = indices[c + 2];
    const a3 = 3 * a,
      b3 = 3 * b,
      d3 = 3 * d;
    target[a3] += source[b3];
    target[a3 + 1] += source[b3 + 1];
    target[a3 + 2] += source[b3 + 2];
    target[b3] += source[d3];
    target[b3 + 1] += source[d3 + 1];
    target[b3 + 2] += source[d3 + 2];
    target[d3] += source[a3];
    target[d3 + 1] += source[a3 + 1];
    target[d3 + 2] += source[a3 + 2];
  }
  addPairs(added, 1, source, target);
  addPairs(repeated, -1, source, target);
  const keep = 1 - weight;
  for (let v = 0; v < degree.length; v++) {
    const o = 3 * v;
    if (degree[v] === 0) {
      target[o] = source[o];
      target[o + 1] = source[o + 1];
      target[o + 2] = source[o + 2];
      continue;
    }
    const neighbourWeight = weight / degree[v];
    target[o] = keep * source[o] + neighbourWeight * target[o];
    target[o + 1] = keep * source[o + 1] + neighbourWeight * target[o + 1];
    target[o + 2] = keep * source[o + 2] + neighbourWeight * target[o + 2];
  }
}
