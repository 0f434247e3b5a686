/**
 * The coarse grid of the two-level surface Gaussian (twoLevelGaussian.ts): a wide sigma is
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

import type { CoarseGrid } from './coarseGridLayout.ts';
import { releaseBuffers } from './releaseBuffers.ts';
import { prolongationWeights, squaredDistance } from './coarseTransfer.ts';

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
export const WIDE_RING = 2;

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
