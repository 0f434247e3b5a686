/**
 * Size and scale measures of a mesh: bounding box, model centre, model radius (the app's
 * characteristic length) and mean edge length (the unit of the smoothing width sigma).
 */

import type { IndexedMesh } from './IndexedMesh.ts';

export type Vector3Tuple = [number, number, number];

/**
 * Axis-aligned bounding box of xyz triples. An empty array gives min = max = (0, 0, 0) so
 * that callers framing an empty scene get a finite answer instead of ±Infinity.
 */
export function boundingBox(positions: Float32Array): { min: Vector3Tuple; max: Vector3Tuple } {
  const vertexCount = Math.floor(positions.length / 3);
  if (vertexCount === 0) return { min: [0, 0, 0], max: [0, 0, 0] };
  let minX = Infinity,
    minY = Infinity,
    minZ = Infinity;
  let maxX = -Infinity,
    maxY = -Infinity,
    maxZ = -Infinity;
  for (let i = 0; i < vertexCount * 3; i += 3) {
    const x = positions[i],
      y = positions[i + 1],
      z = positions[i + 2];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  return { min: [minX, minY, minZ], max: [maxX, maxY, maxZ] };
}

/** Centre of the bounding box (not the vertex centroid, which dense regions would bias). */
export function modelCenter(positions: Float32Array): Vector3Tuple {
  const { min, max } = boundingBox(positions);
  return [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
}

/**
 * Largest distance of a vertex from the bounding-box centre: the radius of a sphere mesh,
 * and a bounding-sphere radius the app can frame the camera with. 0 for an empty array.
 */
export function modelRadius(positions: Float32Array): number {
  const [cx, cy, cz] = modelCenter(positions);
  let maxSquared = 0;
  for (let i = 0; i + 2 < positions.length; i += 3) {
    const dx = positions[i] - cx,
      dy = positions[i + 1] - cy,
      dz = positions[i + 2] - cz;
    const squared = dx * dx + dy * dy + dz * dz;
    if (squared > maxSquared) maxSquared = squared;
  }
  return Math.sqrt(maxSquared);
}

/**
 * Mean length over triangle edges: the three edges of every triangle, so an interior edge
 * shared by two triangles counts twice and a boundary edge once. On a closed mesh this is
 * exactly the mean over unique edges, and it needs no edge deduplication. 0 if there are
 * no triangles.
 */
export function meanEdgeLength(mesh: IndexedMesh): number {
  const { positions, indices } = mesh;
  const triangleCount = Math.floor(indices.length / 3);
  if (triangleCount === 0) return 0;
  let sum = 0;
  for (let t = 0; t < triangleCount * 3; t += 3) {
    const a = indices[t] * 3,
      b = indices[t + 1] * 3,
      c = indices[t + 2] * 3;
    sum += distance(positions, a, b) + distance(positions, b, c) + distance(positions, c, a);
  }
  return sum / (triangleCount * 3);
}

function distance(positions: Float32Array, a: number, b: number): number {
  const dx = positions[a] - positions[b];
  const dy = positions[a + 1] - positions[b + 1];
  const dz = positions[a + 2] - positions[b + 2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}
