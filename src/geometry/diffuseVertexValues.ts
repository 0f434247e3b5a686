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
 * Diffuses `values` (itemSize components per vertex) by `steps` steps (may be fractional).
 * Returns a new array and leaves the input alone, unless `consumeInput`: then the input is
 * one half of the double buffer (one array fewer: 12 MB on a 1M-vertex mesh) and may be
 * what is returned. Vertices without neighbours keep their value. Calls
 * onProgress(done / total) after each step.
 */
export function diffuseVertexValues(
  values: Float32Array,
  itemSize: number,
  adjacency: VertexAdjacency,
  steps: number,
  onProgress?: (fraction: number) => void,
  consumeInput = false,
): Float32Array {
  if (!Number.isInteger(itemSize) || itemSize < 1) {
    throw new RangeError(`diffuseVertexValues: itemSize must be a positive integer, got ${itemSize}`);
  }
  if (!(steps >= 0) || !Number.isFinite(steps)) {
    throw new RangeError(`diffuseVertexValues: steps must be a finite number >= 0, got ${steps}`);
  }
  const vertexCount = adjacency.offsets.length - 1;
  if (values.length !== vertexCount * itemSize) {
    throw new Error(`diffuseVertexValues: ${values.length} values for ${vertexCount} vertices × ${itemSize}`);
  }

  const fullSteps = Math.floor(steps);
  const partialWeight = steps - fullSteps;
  const stepWeights: number[] = new Array<number>(fullSteps).fill(1);
  if (partialWeight > 0) stepWeights.push(partialWeight);

  // Double buffering: each step reads only the previous step's values.
  let current: Float32Array = consumeInput ? values : values.slice();
  let next: Float32Array = new Float32Array(stepWeights.length > 0 ? values.length : 0);
  for (let s = 0; s < stepWeights.length; s++) {
    if (itemSize === 3) diffuseStepVec3(current, next, adjacency, stepWeights[s]);
    else diffuseStep(current, next, itemSize, adjacency, stepWeights[s]);
    const previous = current;
    current = next;
    next = previous;
    onProgress?.((s + 1) / stepWeights.length);
  }
  if (stepWeights.length === 0) onProgress?.(1);
  releaseBuffers(next); // the other half of the double buffer: never an input the caller keeps
  return current;
}

/** One step for xyz vectors, unrolled because this is the hot loop of normal smoothing. */
function diffuseStepVec3(source: Float32Array, target: Float32Array, adjacency: VertexAdjacency, weight: number): void {
  const { offsets, neighbours } = adjacency;
  const vertexCount = offsets.length - 1;
  const keep = 1 - weight;
  for (let v = 0; v < vertexCount; v++) {
    const begin = offsets[v],
      end = offsets[v + 1];
    const o = v * 3;
    if (end === begin) {
      target[o] = source[o];
      target[o + 1] = source[o + 1];
      target[o + 2] = source[o + 2];
      continue;
    }
    let x = 0,
      y = 0,
      z = 0;
    for (let r = begin; r < end; r++) {
      const n = neighbours[r] * 3;
      x += source[n];
      y += source[n + 1];
      z += source[n + 2];
    }
    const neighbourWeight = weight / (end - begin);
    target[o] = keep * source[o] + neighbourWeight * x;
    target[o + 1] = keep * source[o + 1] + neighbourWeight * y;
    target[o + 2] = keep * source[o + 2] + neighbourWeight * z;
  }
}

function diffuseStep(source: Float32Array, target: Float32Array, itemSize: number, adjacency: VertexAdjacency, weight: number): void {
  const { offsets, neighbours } = adjacency;
  const vertexCount = offsets.length - 1;
  const keep = 1 - weight;
  for (let v = 0; v < vertexCount; v++) {
    const begin = offsets[v],
      end = offsets[v + 1];
    const neighbourWeight = end > begin ? weight / (end - begin) : 0;
    const ownWeight = end > begin ? keep : 1;
    for (let c = 0; c < itemSize; c++) {
      let sum = 0;
      for (let r = begin; r < end; r++) sum += source[neighbours[r] * itemSize + c];
      target[v * itemSize + c] = ownWeight * source[v * itemSize + c] + neighbourWeight * sum;
    }
  }
}
