/**
 * The surface Gaussian of the paper's Eq. 5, with its width sigma in model units: the heat
 * kernel exp(-t M) at t = sigma² / 2, M ≈ -Δ on the surface, applied to xyz per vertex.
 *
 * M = H (I - D⁻¹ A) on the one-ring graph: the uniform random-walk Laplacian, scaled per
 * vertex by h_i = 4 / (mean squared length of i's ring edges). One random-walk step moves
 * by a per-axis variance of that mean / 2, which is heat time mean / 4: so h makes M the
 * Laplace-Beltrami operator's discrete stand-in wherever the edges are, and the width is in
 * model units on uneven sampling too. M is similar to a symmetric positive semi-definite
 * matrix (H D⁻¹ is a positive diagonal), so its spectrum is real, in [0, Λ], Λ = 2 max h
 * (Gershgorin), and exp(-t M) is a Chebyshev series in Y = (2 / Λ) M - I
 * (chebyshevHeatKernel.ts) of degree about sqrt(t Λ): linear in sigma / edge length, where
 * explicit diffusion needs (sigma / edge length)² steps.
 *
 * h_i is capped at RING_SCALE_CAP times the mean: a few tiny edges (a scan's slivers)
 * would otherwise set Λ, and the degree, for the whole mesh; such a vertex diffuses a little
 * slower than the rest, a local narrowing of the kernel.
 */

import type { VertexAdjacency } from './vertexAdjacency.ts';
import type { SurfaceGaussianOperator } from './surfaceOperator.ts';
import { heatKernelCoefficients } from './chebyshevHeatKernel.ts';
import { releaseBuffers } from './releaseBuffers.ts';

// re-exported: the callers take the operator and its type from this module
export type { SurfaceGaussianOperator } from './surfaceOperator.ts';

const RING_SCALE_CAP = 4;

// The two-level path (twoLevelGaussian.ts) takes over from a series this long, on a
// mesh this big, costing this many vertex-products (about a second here): below, the
// series is affordable (the wave at 640k triangles and the default sigma: 16.7M, ~0.5 s)
// and exact, and the two-level path differs from it by 0.1-0.3 degrees, 1 at a border.
// Below 100k vertices the series stays under that cost even at the slider's largest sigma
// (a 321k-vertex mesh needs ~190 products there, and the degree grows as the square root
// of the vertex count), so the default scene (41k vertices) never fetches the path's code.
const COARSE_FROM_DEGREE = 24;
const COARSE_FROM_VERTICES = 100_000;
const COARSE_FROM_WORK = 32_000_000;
// Cells of at least this many RMS edges (a cluster of ~6-10 vertices), and sigma spans 2.5-5 of
// them: the coarse series' degree then stays about the same whatever sigma / edge is.
const CELL_EDGES = 2.5;
const SIGMA_CELLS = 2.5;

type TwoLevelPath = typeof import('./twoLevelGaussian.ts');
let twoLevelPath: TwoLevelPath | null = null;

/**
 * Loads the two-level path (a chunk of its own). Until it is loaded, every sigma runs the
 * series on the mesh: the same Gaussian, slower on a big mesh. The Worker awaits this before
 * it smooths a mesh of COARSE_FROM_VERTICES or more.
 */
export async function loadTwoLevelPath(): Promise<void> {
  twoLevelPath ??= await import('./twoLevelGaussian.ts');
}

/** Whether a mesh of this many vertices can take the two-level path (loadTwoLevelPath is then worth its fetch). */
export function mayTakeTwoLevel(vertexCount: number): boolean {
  return vertexCount >= COARSE_FROM_VERTICES;
}

/** The operator of a mesh: one pass over its triangles (positions are read here only). */
export function surfaceGaussianOperator(positions: Float32Array, adjacency: VertexAdjacency): SurfaceGaussianOperator {
  const { indices, degree, added, repeated } = adjacency;
  const vertexCount = degree.length;
  const squaredSum = new Float64Array(vertexCount); // float64: a float32 square of 1e-21 or 1e30 leaves the range
  const squared = (v: number, w: number) => {
    const dx = positions[3 * v] - positions[3 * w],
      dy = positions[3 * v + 1] - positions[3 * w + 1],
      dz = positions[3 * v + 2] - positions[3 * w + 2];
    return dx * dx + dy * dy + dz * dz;
  };
  for (let c = 0; c < indices.length; c += 3) {
    const a = indices[c],
      b = indices[c + 1],
      d = indices[c + 2];
    squaredSum[a] += squared(a, b);
    squaredSum[b] += squared(b, d);
    squaredSum[d] += squared(d, a);
  }
  let cornerTotal = 0;
  for (let v = 0; v < vertexCount; v++) cornerTotal += squaredSum[v];
  for (let p = 0; p < added.length; p += 2) squaredSum[added[p]] += squared(added[p], added[p + 1]);
  for (let p = 0; p < repeated.length; p += 2) squaredSum[repeated[p]] -= squared(repeated[p], repeated[p + 1]);
  let total = 0,
    links = 0;
  for (let v = 0; v < vertexCount; v++) {
    total += squaredSum[v];
    links += degree[v];
  }
  const unitSquared = links > 0 && total > 0 ? total / links : 1;

  // h_i = 4 deg_i / Σ |e|², in units of 1 / unitSquared
  const ringScale = new Float32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++)
    ringScale[v] = degree[v] > 0 && squaredSum[v] > 0 ? (4 * degree[v] * unitSquared) / squaredSum[v] : 0;
  releaseBuffers(squaredSum);
  let scaleSum = 0,
    scaled = 0;
  for (let v = 0; v < vertexCount; v++) {
    if (!(ringScale[v] > 0)) continue;
    scaleSum += ringScale[v];
    scaled++;
  }
  const cap = scaled > 0 ? (RING_SCALE_CAP * scaleSum) / scaled : 0;
  let largest = 0;
  for (let v = 0; v < vertexCount; v++) {
    if (ringScale[v] > cap) ringScale[v] = cap;
    if (ringScale[v] > largest) largest = ringScale[v];
  }
  const spectralBound = 2 * largest;
  const neighbourWeight = ringScale;
  for (let v = 0; v < vertexCount; v++)
    neighbourWeight[v] = degree[v] > 0 && spectralBound > 0 ? (2 * ringScale[v]) / (spectralBound * degree[v]) : 0;
  const cellUnit = indices.length > 0 && cornerTotal > 0 ? Math.sqrt(cornerTotal / indices.length) : Math.sqrt(unitSquared);
  return { adjacency, neighbourWeight, spectralBound, lengthUnit: Math.sqrt(unitSquared), cellUnit, positions };
}

/**
 * The operator as the triangles alone give it (each corner's link counts, no corrections):
 * what the two-level path reads (the RMS edge, Λ) without building the adjacency, 0.5 s on
 * 2M triangles. The series must not run on it (a border's links are one-way): see takesTwoLevel.
 */
export function cornerOperator(positions: Float32Array, indices: Uint32Array, vertexCount: number): SurfaceGaussianOperator {
  const degree = new Uint32Array(vertexCount);
  for (let c = 0; c < indices.length; c++) degree[indices[c]]++;
  return surfaceGaussianOperator(positions, { indices, degree, added: new Uint32Array(0), repeated: new Uint32Array(0) });
}

/** Whether applySurfaceGaussian takes the two-level path for sigma on this operator. */
export function takesTwoLevel(operator: SurfaceGaussianOperator, sigma: number): boolean {
  return twoLevelCell(operator, sigma, surfaceGaussianDegree(operator, sigma)) !== null;
}

/**
 * The coarse cell for sigma, or null when the series on the mesh is cheaper (or the positions
 * are gone). The cell is CELL_EDGES RMS edges times a power of two, so that dragging sigma
 * within an octave reuses the grid; sigma spans at least SIGMA_CELLS cells, so that the blurs
 * (about half a cell) leave most of it to the coarse series.
 */
function twoLevelCell(operator: SurfaceGaussianOperator, sigma: number, fineDegree: number): number | null {
  const positions = operator.positions;
  const vertexCount = operator.adjacency.degree.length;
  const smallest = CELL_EDGES * (operator.cellUnit ?? operator.lengthUnit);
  if (
    fineDegree <= COARSE_FROM_DEGREE ||
    vertexCount < (operator.twoLevelFrom?.vertices ?? COARSE_FROM_VERTICES) ||
    fineDegree * vertexCount < (operator.twoLevelFrom?.work ?? COARSE_FROM_WORK) ||
    sigma < SIGMA_CELLS * smallest ||
    !twoLevelPath ||
    !positions ||
    positions.length !== 3 * vertexCount
  )
    return null;
  return smallest * 2 ** Math.floor(Math.log2(sigma / (SIGMA_CELLS * smallest)));
}

/** Frees the operator's arrays and its coarse grid's (its index is the mesh's, and stays). */
export function releaseSurfaceGaussianOperator(operator: SurfaceGaussianOperator): void {
  const { degree, added, repeated } = operator.adjacency;
  releaseBuffers(degree, added, repeated, operator.neighbourWeight);
  twoLevelPath?.releaseCoarse(operator);
}

/** Frees the operator's coarse grid alone (kept otherwise for the next sigma of its octave). */
export function releaseCoarseLevel(operator: SurfaceGaussianOperator): void {
  twoLevelPath?.releaseCoarse(operator);
}

/** The number of Y products a Gaussian of width sigma (model units) takes on this operator. */
export function surfaceGaussianDegree(operator: SurfaceGaussianOperator, sigma: number): number {
  return heatKernelCoefficients(heatKernelBeta(operator, sigma)).length - 1;
}

function heatKernelBeta(operator: SurfaceGaussianOperator, sigma: number): number {
  const relative = sigma / operator.lengthUnit;
  return ((relative * relative) / 2) * (operator.spectralBound / 2);
}

/**
 * exp(-(sigma² / 2) M) applied to `values` (xyz per vertex; linear: the caller normalises).
 * Returns a new array and leaves the input alone, unless `consumeInput`: the input is then
 * freed as the result is made (the series reads it to the end: Clenshaw's recurrence, two
 * working arrays beside it). sigma = 0 returns the values (a copy unless consumed). Calls onProgress(done / total) after each product.
 * A wide sigma on a big mesh (twoLevelCell) is smoothed on a coarse grid instead
 * (twoLevelGaussian.ts, once loaded), kept on the operator for the next sigma of its octave.
 */
export function applySurfaceGaussian(
  values: Float32Array,
  operator: SurfaceGaussianOperator,
  sigma: number,
  onProgress?: (fraction: number) => void,
  consumeInput = false,
): Float32Array {
  const vertexCount = operator.adjacency.degree.length;
  if (values.length !== vertexCount * 3) throw new Error(`surface Gaussian: ${values.length} values for ${vertexCount} vertices × 3`);
  const coefficients = heatKernelCoefficients(heatKernelBeta(operator, sigma));
  const degree = coefficients.length - 1;
  const cellSize = twoLevelCell(operator, sigma, degree);
  if (cellSize !== null) return twoLevelPath!.applyTwoLevelGaussian(values, operator, sigma, cellSize, onProgress, consumeInput);
  if (degree === 0) {
    onProgress?.(1);
    const kept: Float32Array = consumeInput ? values : values.slice();
    if (coefficients[0] !== 2) for (let i = 0; i < kept.length; i++) kept[i] *= coefficients[0] / 2;
    return kept;
  }

  const sum = clenshawSeries(values, operator, coefficients, onProgress);
  if (consumeInput) releaseBuffers(values);
  return sum;
}

/**
 * The series by Clenshaw's recurrence: it reads x in every step instead of copying it, so an
 * input that must stay costs two working arrays, where the forward recurrence
 * T_{k+1} = 2 Y T_k - T_{k-1} took three (12 MB fewer on 1M vertices, at the detail floor,
 * which runs beside n and n_s):
 *   b_d = c_d x,  b_k = c_k x + 2 Y b_{k+1} - b_{k+2},  f = (c_0 / 2) x + Y b_1 - b_2.
 * The same number of products; stable for a Chebyshev series as the forward one is.
 */
function clenshawSeries(
  values: Float32Array,
  operator: SurfaceGaussianOperator,
  coefficients: Float64Array,
  onProgress?: (fraction: number) => void,
): Float32Array {
  const degree = coefficients.length - 1;
  let above = new Float32Array(values.length); // b_{k+1}
  let twoAbove = new Float32Array(values.length); // b_{k+2}, overwritten with b_k
  const top = coefficients[degree];
  for (let i = 0; i < values.length; i++) above[i] = top * values[i];
  for (let k = degree - 1; k >= 1; k--) {
    chebyshevStep(above, twoAbove, operator, 2, -1, values, coefficients[k]);
    const newest = twoAbove;
    twoAbove = above;
    above = newest;
    onProgress?.((degree - k) / degree);
  }
  chebyshevStep(above, twoAbove, operator, 1, -1, values, coefficients[0] / 2);
  onProgress?.(1);
  releaseBuffers(above);
  return twoAbove;
}

/** M v, the operator the Gaussian is the heat kernel of: h_i (v_i - mean of v over i's ring), in 1 / length². */
export function applySurfaceLaplacian(values: Float32Array, operator: SurfaceGaussianOperator): Float32Array {
  const product = new Float32Array(values.length);
  chebyshevStep(values, product, operator, 1, 0, null, 0); // Y v
  const half = operator.spectralBound / 2 / operator.lengthUnit ** 2;
  for (let i = 0; i < product.length; i++) product[i] = half * (product[i] + values[i]);
  return product;
}

/**
 * target <- scale Y source + keep target (+ addendWeight addend: Clenshaw's c_k x, in the
 * same pass). Unrolled: this is the hot loop of the smoothing.
 * The neighbour sums are gathered by walking the triangles (each corner links to the next
 * corner), then corrected by the adjacency's added and repeated links.
 */
function chebyshevStep(
  source: Float32Array,
  target: Float32Array,
  operator: SurfaceGaussianOperator,
  scale: number,
  keep: number,
  addend: Float32Array | null,
  addendWeight: number,
): void {
  const { adjacency, neighbourWeight } = operator;
  const { indices, degree, added, repeated } = adjacency;
  if (addend)
    for (let v = 0, o = 0; v < degree.length; v++, o += 3) {
      const diagonal = scale * (neighbourWeight[v] * degree[v] - 1);
      target[o] = diagonal * source[o] + keep * target[o] + addendWeight * addend[o];
      target[o + 1] = diagonal * source[o + 1] + keep * target[o + 1] + addendWeight * addend[o + 1];
      target[o + 2] = diagonal * source[o + 2] + keep * target[o + 2] + addendWeight * addend[o + 2];
    }
  else
    for (let v = 0, o = 0; v < degree.length; v++, o += 3) {
      const diagonal = scale * (neighbourWeight[v] * degree[v] - 1);
      target[o] = diagonal * source[o] + keep * target[o];
      target[o + 1] = diagonal * source[o + 1] + keep * target[o + 1];
      target[o + 2] = diagonal * source[o + 2] + keep * target[o + 2];
    }
  for (let c = 0; c < indices.length; c += 3) {
    const a = indices[c],
      b = indices[c + 1],
      d = indices[c + 2];
    const a3 = 3 * a,
      b3 = 3 * b,
      d3 = 3 * d;
    const wa = scale * neighbourWeight[a],
      wb = scale * neighbourWeight[b],
      wd = scale * neighbourWeight[d];
    target[a3] -= wa * source[b3];
    target[a3 + 1] -= wa * source[b3 + 1];
    target[a3 + 2] -= wa * source[b3 + 2];
    target[b3] -= wb * source[d3];
    target[b3 + 1] -= wb * source[d3 + 1];
    target[b3 + 2] -= wb * source[d3 + 2];
    target[d3] -= wd * source[a3];
    target[d3 + 1] -= wd * source[a3 + 1];
    target[d3 + 2] -= wd * source[a3 + 2];
  }
  addScaledPairs(added, -scale, neighbourWeight, source, target);
  addScaledPairs(repeated, scale, neighbourWeight, source, target);
}

/** target[v] += sign * weight[v] * source[w] for each (v, w) pair. */
function addScaledPairs(pairs: Uint32Array, sign: number, weight: Float32Array, source: Float32Array, target: Float32Array): void {
  for (let p = 0; p < pairs.length; p += 2) {
    const v = pairs[p];
    const v3 = 3 * v,
      w3 = 3 * pairs[p + 1];
    const w = sign * weight[v];
    target[v3] += w * source[w3];
    target[v3 + 1] += w * source[w3 + 1];
    target[v3 + 2] += w * source[w3 + 2];
  }
}
