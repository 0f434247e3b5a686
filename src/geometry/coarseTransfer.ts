/**
 * Between the mesh and its coarse grid (coarseGrid.ts): restriction is the members' mean;
 * prolongation a tilted falloff mean over the vertex's cluster and its coarse neighbours.
 */

import type { CoarseGrid } from './coarseGridLayout.ts';
import { tilt } from './tiltedWeights.ts';

let scratchOffsets = new Float64Array(64);
const scratchMoments = new Float64Array(10);

export function squaredDistance(positions: Float32Array, v: number, centroids: Float32Array, j: number): number {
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
export function prolongationWeights(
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
