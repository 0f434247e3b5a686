/**
 * The coarse grid of the two-level surface Gaussian (surfaceGaussian.ts): a wide sigma is
 * smoothed on clusters of vertices, not on the vertices, so that its Chebyshev series runs on
 * a graph about ten times smaller, with several times fewer terms.
 *
 * Clusters: the vertices in one cell of a voxel grid AND connected by mesh edges inside it,
 * so the two faces of a thin part never share one. Their centroids are joined where a mesh
 * edge joins their members (deduplicated in an open-addressing table).
 * The coarse operator is not the mesh's uniform random walk: centroids lie unevenly (a cell
 * holds 2 or 3 columns of a grid), and a uniform walk over them drifts (errors of 7 % of a
 * sinusoid's amplitude, measured). Its weights are distance falloffs over the clusters two
 * coarse edges around, tilted to a zero first moment (coarseOperator).
 * Restriction: the members' mean. Prolongation: a vertex takes the weighted mean of its
 * cluster's and that cluster's coarse neighbours' values, falloff weights (1 - d² / R²)², d
 * the distance to a centroid, R the cell size (every centroid within R lies in one of the 27
 * cells around the vertex's), tilted in the same way: smooth across cluster borders, and a
 * linear field is reproduced. Both are blurs: their per-axis variances are measured here,
 * and the coarse Gaussian is narrowed by them (Gaussians compose with their variances added).
 */

import { releaseBuffers } from './releaseBuffers.ts';
import { heatKernelCoefficients } from './chebyshevHeatKernel.ts';

export interface CoarseGrid {
  cellSize: number;
  /** Each fine vertex's cluster. */
  cluster: Uint32Array;
  memberCount: Uint32Array;
  /** Cluster centroids, xyz. */
  positions: Float32Array;
  /** Each cluster's coarse neighbours (CSR), for the prolongation. */
  ringStart: Uint32Array;
  ring: Uint32Array;
  /** The clusters within WIDE_RING cells of each, two coarse edges away at most (CSR), for the coarse operator. */
  wideStart: Uint32Array;
  wide: Uint32Array;
  /** The per-axis variance the restriction and the prolongation add, in length². */
  addedVariance: number;
}

/** 10 bits per axis: two ends of an edge share a code only in one cell, unless the edge spans 1024 cells on every axis. */
function cellCodes(positions: Float32Array, vertexCount: number, cellSize: number): Uint32Array {
  const low = [Infinity, Infinity, Infinity];
  for (let o = 0; o < 3 * vertexCount; o += 3) for (let a = 0; a < 3; a++) low[a] = Math.min(low[a], positions[o + a]);
  const codes = new Uint32Array(vertexCount);
  const inverse = 1 / cellSize;
  for (let v = 0, o = 0; v < vertexCount; v++, o += 3) {
    const x = Math.floor((positions[o] - low[0]) * inverse) & 1023,
      y = Math.floor((positions[o + 1] - low[1]) * inverse) & 1023,
      z = Math.floor((positions[o + 2] - low[2]) * inverse) & 1023;
    codes[v] = x | (y << 10) | (z << 20);
  }
  return codes;
}

/** Union-find over the edges inside a cell; the root is the set's smallest vertex, so parent[v] <= v. */
function clusterVertices(indices: Uint32Array, codes: Uint32Array): { cluster: Uint32Array; count: number } {
  const parent = new Uint32Array(codes.length);
  for (let v = 0; v < parent.length; v++) parent[v] = v;
  const find = (v: number) => {
    while (parent[v] !== v) v = parent[v] = parent[parent[v]]; // path halving
    return v;
  };
  const union = (a: number, b: number) => {
    if (codes[a] !== codes[b]) return;
    const ra = find(a),
      rb = find(b);
    if (ra < rb) parent[rb] = ra;
    else if (rb < ra) parent[ra] = rb;
  };
  for (let c = 0; c + 2 < indices.length; c += 3) {
    union(indices[c], indices[c + 1]);
    union(indices[c + 1], indices[c + 2]);
    union(indices[c + 2], indices[c]);
  }
  // compact ids in place: a root (parent[v] = v) takes the next id; any other vertex's parent
  // is smaller, so it already holds its set's id
  let count = 0;
  for (let v = 0; v < parent.length; v++) parent[v] = parent[v] === v ? count++ : parent[parent[v]];
  return { cluster: parent, count };
}

/** The unique cluster pairs joined by a mesh edge, as (a, b) with a < b: an open-addressing table. */
function coarseEdges(indices: Uint32Array, cluster: Uint32Array, clusterCount: number): Uint32Array {
  let capacity = 1 << Math.max(4, Math.ceil(Math.log2(8 * clusterCount)));
  let low = new Uint32Array(capacity).fill(0xffffffff),
    high = new Uint32Array(capacity);
  let count = 0;
  const insert = (a: number, b: number): void => {
    let slot = (Math.imul(a, 0x9e3779b1) ^ Math.imul(b, 0x85ebca77)) >>> 0;
    for (;;) {
      slot &= capacity - 1;
      if (low[slot] === 0xffffffff) break;
      if (low[slot] === a && high[slot] === b) return;
      slot++;
    }
    low[slot] = a;
    high[slot] = b;
    if (++count * 2 <= capacity) return;
    const [oldLow, oldHigh] = [low, high];
    capacity *= 2;
    low = new Uint32Array(capacity).fill(0xffffffff);
    high = new Uint32Array(capacity);
    count = 0;
    for (let s = 0; s < oldLow.length; s++) if (oldLow[s] !== 0xffffffff) insert(oldLow[s], oldHigh[s]);
    releaseBuffers(oldLow, oldHigh);
  };
  const link = (v: number, w: number) => {
    const a = cluster[v],
      b = cluster[w];
    if (a < b) insert(a, b);
    else if (b < a) insert(b, a);
  };
  for (let c = 0; c + 2 < indices.length; c += 3) {
    link(indices[c], indices[c + 1]);
    link(indices[c + 1], indices[c + 2]);
    link(indices[c + 2], indices[c]);
  }
  const pairs = new Uint32Array(2 * count);
  for (let s = 0, p = 0; s < capacity; s++)
    if (low[s] !== 0xffffffff) {
      pairs[p++] = low[s];
      pairs[p++] = high[s];
    }
  releaseBuffers(low, high);
  return pairs;
}

export function buildCoarseGrid(positions: Float32Array, indices: Uint32Array, vertexCount: number, cellSize: number): CoarseGrid {
  const codes = cellCodes(positions, vertexCount, cellSize);
  const { cluster, count } = clusterVertices(indices, codes);
  releaseBuffers(codes);

  const sums = new Float64Array(3 * count);
  const memberCount = new Uint32Array(count);
  for (let v = 0; v < vertexCount; v++) {
    const j = cluster[v];
    memberCount[j]++;
    for (let a = 0; a < 3; a++) sums[3 * j + a] += positions[3 * v + a];
  }
  const centroids = new Float32Array(3 * count);
  for (let j = 0; j < count; j++) for (let a = 0; a < 3; a++) centroids[3 * j + a] = sums[3 * j + a] / memberCount[j];
  releaseBuffers(sums);

  const pairs = coarseEdges(indices, cluster, count);
  const edgeCount = pairs.length / 2;
  const ringStart = new Uint32Array(count + 1);
  for (let e = 0; e < edgeCount; e++) {
    const a = pairs[2 * e],
      b = pairs[2 * e + 1];
    ringStart[a + 1]++;
    ringStart[b + 1]++;
  }
  for (let j = 0; j < count; j++) ringStart[j + 1] += ringStart[j];
  const ring = new Uint32Array(2 * edgeCount);
  const fill = ringStart.slice(0, count);
  for (let e = 0; e < edgeCount; e++) {
    const a = pairs[2 * e],
      b = pairs[2 * e + 1];
    ring[fill[a]++] = b;
    ring[fill[b]++] = a;
  }
  releaseBuffers(pairs, fill);
  const [wideStart, wide] = wideRings(ringStart, ring, centroids, cellSize);

  const grid: CoarseGrid = {
    cellSize,
    cluster,
    memberCount,
    positions: centroids,
    ringStart,
    ring,
    wideStart,
    wide,
    addedVariance: 0,
  };
  // the blurs' second moments, per axis of the surface (two of them: |d|² / 2), averaged over
  // the vertices: over every stride-th of a big mesh (a mean, not the time of a prolongation)
  const stride = Math.max(1, Math.floor(vertexCount / 16384));
  let moment = 0,
    sampled = 0;
  for (let v = 0; v < vertexCount; v += stride, sampled++)
    moment += squaredDistance(positions, v, centroids, cluster[v]) + prolongationWeights(grid, positions, v, null, null);
  grid.addedVariance = moment / (2 * Math.max(1, sampled));
  return grid;
}

/**
 * The coarse operator's rings: a cluster's neighbours and theirs, within WIDE_RING cells.
 * The coarse edges alone miss one diagonal wherever the mesh's triangles cross a cell corner
 * the other way, and a walk over them is anisotropic; weighted by distance (coarseOperator)
 * the wide ring holds every direction.
 */
const WIDE_RING = 2;

function wideRings(ringStart: Uint32Array, ring: Uint32Array, centroids: Float32Array, cellSize: number): [Uint32Array, Uint32Array] {
  const count = ringStart.length - 1;
  const limit = (WIDE_RING * cellSize) ** 2;
  const seenBy = new Int32Array(count).fill(-1);
  const wideStart = new Uint32Array(count + 1);
  let wide = new Uint32Array(4 * ring.length);
  let length = 0;
  for (let i = 0; i < count; i++) {
    seenBy[i] = i;
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++)
      for (let q = ring[r], s = ringStart[q] - 1; s < ringStart[q + 1]; s++) {
        const j = s < ringStart[q] ? q : ring[s];
        if (seenBy[j] === i) continue;
        seenBy[j] = i;
        const dx = centroids[3 * j] - centroids[3 * i],
          dy = centroids[3 * j + 1] - centroids[3 * i + 1],
          dz = centroids[3 * j + 2] - centroids[3 * i + 2];
        if (dx * dx + dy * dy + dz * dz >= limit) continue;
        if (length === wide.length) {
          const larger = new Uint32Array(2 * wide.length);
          larger.set(wide);
          releaseBuffers(wide);
          wide = larger;
        }
        wide[length++] = j;
      }
    wideStart[i + 1] = length;
  }
  releaseBuffers(seenBy);
  const trimmed = wide.slice(0, length);
  releaseBuffers(wide);
  return [wideStart, trimmed];
}

function squaredDistance(positions: Float32Array, v: number, centroids: Float32Array, j: number): number {
  const dx = positions[3 * v] - centroids[3 * j],
    dy = positions[3 * v + 1] - centroids[3 * j + 1],
    dz = positions[3 * v + 2] - centroids[3 * j + 2];
  return dx * dx + dy * dy + dz * dz;
}

/**
 * Vertex v's prolongation: writes the weighted mean of `coarse` into target (when given) and
 * returns the weights' second moment about v. The falloff weights are tilted by (1 + mu . d)
 * so that their first moment is zero (a linear field is reproduced: no drift where the
 * centroids lie unevenly around v). A vertex no centroid is within R of takes its cluster's value.
 */
function prolongationWeights(
  grid: CoarseGrid,
  positions: Float32Array,
  v: number,
  coarse: Float32Array | null,
  target: Float32Array | null,
): number {
  const { cluster, ringStart, ring, positions: centroids, cellSize } = grid;
  const inverse = 1 / cellSize;
  const own = cluster[v];
  const px = positions[3 * v],
    py = positions[3 * v + 1],
    pz = positions[3 * v + 2];
  const start = ringStart[own] - 1,
    end = ringStart[own + 1];
  if (4 * (end - start) > scratchOffsets.length) scratchOffsets = new Float64Array(8 * (end - start));
  const offsets = scratchOffsets;
  // the candidates' offsets (in cells) and falloff weights, and the moments the tilt needs
  let m0 = 0,
    m1 = 0,
    m2 = 0,
    m3 = 0,
    xx = 0,
    yy = 0,
    zz = 0,
    xy = 0,
    xz = 0,
    yz = 0;
  for (let r = start, o = 0; r < end; r++, o += 4) {
    const j = r === start ? own : ring[r];
    const dx = (centroids[3 * j] - px) * inverse,
      dy = (centroids[3 * j + 1] - py) * inverse,
      dz = (centroids[3 * j + 2] - pz) * inverse;
    const f = 1 - (dx * dx + dy * dy + dz * dz);
    const b = f > 0 ? f * f : 0;
    offsets[o] = dx;
    offsets[o + 1] = dy;
    offsets[o + 2] = dz;
    offsets[o + 3] = b;
    m0 += b;
    m1 += b * dx;
    m2 += b * dy;
    m3 += b * dz;
    xx += b * dx * dx;
    yy += b * dy * dy;
    zz += b * dz * dz;
    xy += b * dx * dy;
    xz += b * dx * dz;
    yz += b * dy * dz;
  }
  let weightSum = 0,
    second = 0,
    x = 0,
    y = 0,
    z = 0;
  if (m0 > 0) {
    scratchMoments.set([m0, m1, m2, m3, xx, yy, zz, xy, xz, yz]);
    const [mx, my, mz] = tilt(scratchMoments);
    for (let r = start, o = 0; r < end; r++, o += 4) {
      if (!(offsets[o + 3] > 0)) continue;
      const dx = offsets[o],
        dy = offsets[o + 1],
        dz = offsets[o + 2];
      const w = offsets[o + 3] * Math.max(0, 1 + mx * dx + my * dy + mz * dz);
      weightSum += w;
      second += w * (dx * dx + dy * dy + dz * dz);
      if (coarse) {
        const j3 = 3 * (r === start ? own : ring[r]);
        x += w * coarse[j3];
        y += w * coarse[j3 + 1];
        z += w * coarse[j3 + 2];
      }
    }
  }
  if (!(weightSum > 0)) {
    if (target) target.set(coarse!.subarray(3 * own, 3 * own + 3), 3 * v);
    return squaredDistance(positions, v, centroids, own);
  }
  if (target) {
    target[3 * v] = x / weightSum;
    target[3 * v + 1] = y / weightSum;
    target[3 * v + 2] = z / weightSum;
  }
  return (second / weightSum) * cellSize * cellSize;
}

let scratchOffsets = new Float64Array(64);
const scratchMoments = new Float64Array(10);
const scratchTilt = new Float64Array(3);

/**
 * Adds offset d (in cells) with its falloff weight b = (1 - |d|²)²₊ (or 1 when not `falloff`):
 * moments = [sum b, sum b d (3), sum b d d^T (xx, yy, zz, xy, xz, yz)].
 */
function accumulateMoments(moments: Float64Array, dx: number, dy: number, dz: number, falloff: boolean): void {
  const f = 1 - (dx * dx + dy * dy + dz * dz);
  if (falloff && f <= 0) return;
  const b = falloff ? f * f : 1;
  moments[0] += b;
  moments[1] += b * dx;
  moments[2] += b * dy;
  moments[3] += b * dz;
  moments[4] += b * dx * dx;
  moments[5] += b * dy * dy;
  moments[6] += b * dz * dz;
  moments[7] += b * dx * dy;
  moments[8] += b * dx * dz;
  moments[9] += b * dy * dz;
}

/**
 * mu with (S + eps tr(S) I) mu = -m: the tilt that zeroes the first moment m. The
 * regularisation keeps mu small along the normal, where a curved ring's offsets hardly vary.
 */
function tilt(moments: Float64Array): Float64Array {
  const eps = 0.05 * (moments[4] + moments[5] + moments[6]);
  const a = moments[4] + eps,
    d = moments[5] + eps,
    f = moments[6] + eps,
    b = moments[7],
    c = moments[8],
    e = moments[9];
  // symmetric [[a b c] [b d e] [c e f]], by its adjugate
  const A = d * f - e * e,
    B = c * e - b * f,
    C = b * e - c * d,
    D = a * f - c * c,
    E = b * c - a * e,
    F = a * d - b * b;
  const det = a * A + b * B + c * C;
  if (!(Math.abs(det) > 1e-30)) return scratchTilt.fill(0);
  const mx = -moments[1],
    my = -moments[2],
    mz = -moments[3];
  scratchTilt[0] = (A * mx + B * my + C * mz) / det;
  scratchTilt[1] = (B * mx + D * my + E * mz) / det;
  scratchTilt[2] = (C * mx + E * my + F * mz) / det;
  return scratchTilt;
}

/**
 * The coarse heat operator: M = H (I - W), W's row i the uniform weights over i's coarse
 * ring tilted (as the prolongation's) to a zero first moment: the plain random walk drifts
 * where centroids lie unevenly, and the coarse grid's do. h_i = 4 / sum_j w_ij |d_ij|².
 * Y = (2 / Λ) M - I as edge weights: Y x_i = (a_i - 1) x_i - sum_j edgeWeight_ij x_j.
 */
export interface CoarseOperator {
  scale: Float32Array;
  edgeWeight: Float32Array;
  spectralBound: number;
}

export function coarseOperator(grid: CoarseGrid): CoarseOperator {
  const { wideStart: ringStart, wide: ring, positions, cellSize } = grid;
  const count = ringStart.length - 1;
  const scale = new Float32Array(count);
  const edgeWeight = new Float32Array(ring.length);
  const moments = scratchMoments;
  const unit = WIDE_RING * cellSize; // offsets in units of the ring's reach: the falloff is (1 - |d|²)²
  const offset = (i: number, j: number, a: number) => (positions[3 * j + a] - positions[3 * i + a]) / unit;
  let scaleSum = 0,
    scaled = 0;
  for (let i = 0; i < count; i++) {
    moments.fill(0);
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++)
      accumulateMoments(moments, offset(i, ring[r], 0), offset(i, ring[r], 1), offset(i, ring[r], 2), true);
    const [mx, my, mz] = moments[0] > 0 ? tilt(moments) : scratchTilt.fill(0);
    let weightSum = 0,
      second = 0;
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++) {
      const dx = offset(i, ring[r], 0),
        dy = offset(i, ring[r], 1),
        dz = offset(i, ring[r], 2);
      const d2 = dx * dx + dy * dy + dz * dz;
      const w = Math.max(0, 1 - d2) ** 2 * Math.max(0, 1 + mx * dx + my * dy + mz * dz);
      edgeWeight[r] = w;
      weightSum += w;
      second += w * d2;
    }
    // a cluster with no other within reach (a long edge's end) keeps its value: weights 0
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++) edgeWeight[r] = weightSum > 0 ? edgeWeight[r] / weightSum : 0;
    // in 1 / cellSize², the series' unit
    scale[i] = weightSum > 0 && second > 0 ? (4 * weightSum) / (second * WIDE_RING * WIDE_RING) : 0;
    if (scale[i] > 0) {
      scaleSum += scale[i];
      scaled++;
    }
  }
  const cap = scaled > 0 ? (4 * scaleSum) / scaled : 0;
  let largest = 0;
  for (let i = 0; i < count; i++) largest = Math.max(largest, (scale[i] = Math.min(scale[i], cap)));
  const spectralBound = 2 * largest;
  for (let i = 0; i < count; i++) {
    scale[i] = spectralBound > 0 ? (2 * scale[i]) / spectralBound : 0;
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++) edgeWeight[r] *= scale[i];
  }
  return { scale, edgeWeight, spectralBound };
}

/** exp(-(sigma² / 2) M) on the coarse grid (Chebyshev series, as surfaceGaussian.ts on the mesh); consumes `values`. */
export function coarseHeatKernel(
  grid: CoarseGrid,
  operator: CoarseOperator,
  values: Float32Array,
  sigma: number,
  onProgress?: (fraction: number) => void,
): Float32Array {
  const relative = sigma / grid.cellSize;
  const coefficients = heatKernelCoefficients(((relative * relative) / 2) * (operator.spectralBound / 2));
  const degree = coefficients.length - 1;
  let previous: Float32Array = values;
  let current: Float32Array = new Float32Array(values.length);
  const sum = new Float32Array(values.length);
  const step = (source: Float32Array, target: Float32Array, factor: number, keep: number, sumWeight: number) => {
    const { scale, edgeWeight } = operator;
    const { wideStart: ringStart, wide: ring } = grid;
    for (let i = 0, o = 0; i < scale.length; i++, o += 3) {
      const diagonal = factor * (scale[i] - 1);
      let x = diagonal * source[o],
        y = diagonal * source[o + 1],
        z = diagonal * source[o + 2];
      for (let r = ringStart[i]; r < ringStart[i + 1]; r++) {
        const w = factor * edgeWeight[r],
          j3 = 3 * ring[r];
        x -= w * source[j3];
        y -= w * source[j3 + 1];
        z -= w * source[j3 + 2];
      }
      target[o] = x + keep * target[o];
      target[o + 1] = y + keep * target[o + 1];
      target[o + 2] = z + keep * target[o + 2];
      sum[o] += sumWeight * source[o];
      sum[o + 1] += sumWeight * source[o + 1];
      sum[o + 2] += sumWeight * source[o + 2];
    }
  };
  if (degree === 0) {
    for (let i = 0; i < sum.length; i++) sum[i] = (coefficients[0] / 2) * values[i];
  } else {
    step(previous, current, 1, 0, coefficients[0] / 2);
    onProgress?.(1 / degree);
    for (let k = 1; k < degree; k++) {
      step(current, previous, 2, -1, coefficients[k]);
      [previous, current] = [current, previous];
      onProgress?.((k + 1) / degree);
    }
    for (let i = 0; i < sum.length; i++) sum[i] += coefficients[degree] * current[i];
  }
  releaseBuffers(previous, current);
  return sum;
}

/** The members' mean of an xyz field, per cluster. */
export function restrictToGrid(grid: CoarseGrid, values: Float32Array): Float32Array {
  const { cluster, memberCount } = grid;
  const coarse = new Float32Array(3 * memberCount.length);
  for (let v = 0; v < cluster.length; v++) {
    const o = 3 * cluster[v];
    coarse[o] += values[3 * v];
    coarse[o + 1] += values[3 * v + 1];
    coarse[o + 2] += values[3 * v + 2];
  }
  for (let j = 0; j < memberCount.length; j++) for (let a = 0; a < 3; a++) coarse[3 * j + a] /= memberCount[j];
  return coarse;
}

/** The coarse field interpolated back onto the vertices, into target. */
export function prolongFromGrid(grid: CoarseGrid, positions: Float32Array, coarse: Float32Array, target: Float32Array): void {
  for (let v = 0; v < grid.cluster.length; v++) prolongationWeights(grid, positions, v, coarse, target);
}
