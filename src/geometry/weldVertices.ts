/**
 * Vertex welding: joins vertices that lie within a tolerance of each other, so that a
 * triangle soup (or a mesh with seams split for UVs or flat normals) becomes one connected
 * surface whose vertex neighbourhoods the normal smoothing can walk.
 *
 * Method: a spatial hash grid of cell size 2 × tolerance over the bounding box. A point
 * whose neighbours within the tolerance can lie in at most two cells per axis (its own and
 * the one on the nearer side), so 8 cells are searched instead of the 27 a grid with cell
 * size = tolerance needs. Cells are hashed to integers (no string keys); each bucket holds
 * a chain of representative vertices, linked through typed arrays.
 *
 * Merging is greedy in input order: a vertex joins the first representative found within
 * the tolerance (its own cell is searched first), and a representative keeps its own
 * position (no averaging). Triangles that become degenerate (two equal welded corners) are
 * dropped, and vertices no surviving triangle uses are dropped with them.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { boundingBox } from './meshMetrics.ts';

/**
 * @param positions xyz triples.
 * @param indices triangle index triples, or null for a non-indexed triangle soup
 *   (every 3 consecutive vertices form a triangle).
 * @param relativeTolerance merge distance as a fraction of the bounding-box diagonal.
 */
export function weldVertices(positions: Float32Array, indices: Uint32Array | null, relativeTolerance = 1e-6): IndexedMesh {
  if (positions.length % 3 !== 0) {
    throw new Error(`weldVertices: positions length ${positions.length} is not a multiple of 3`);
  }
  if (!(relativeTolerance >= 0) || !Number.isFinite(relativeTolerance)) {
    throw new RangeError(`weldVertices: relativeTolerance must be a finite number >= 0, got ${relativeTolerance}`);
  }
  const inputVertexCount = positions.length / 3;
  const cornerIndices = indices ?? soupIndices(inputVertexCount);
  if (cornerIndices.length % 3 !== 0) {
    throw new Error(`weldVertices: indices length ${cornerIndices.length} is not a multiple of 3`);
  }
  for (let i = 0; i < cornerIndices.length; i++) {
    if (cornerIndices[i] >= inputVertexCount) {
      throw new Error(`weldVertices: index ${cornerIndices[i]} out of range (${inputVertexCount} vertices)`);
    }
  }

  // NaN would slip through the bounding box (comparisons with NaN are false) and then
  // poison the grid, so reject it up front.
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new Error(`weldVertices: coordinate ${i % 3} of vertex ${Math.floor(i / 3)} is not finite (${positions[i]})`);
    }
  }
  const { min, max } = boundingBox(positions);
  const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  const tolerance = relativeTolerance * diagonal;
  const toleranceSquared = tolerance * tolerance;
  // With tolerance 0 only exact duplicates merge, and any cell size finds them; a size
  // relative to the model keeps cells small enough that chains stay short.
  const cellSize = tolerance > 0 ? 2 * tolerance : diagonal > 0 ? diagonal * 1e-6 : 1;
  const inverseCellSize = 1 / cellSize;

  const representativeOf = clusterVertices(positions, min, inverseCellSize, toleranceSquared);
  return remapTriangles(positions, cornerIndices, representativeOf);
}

/** Index buffer 0, 1, 2, … for a non-indexed soup. */
function soupIndices(vertexCount: number): Uint32Array {
  const indices = new Uint32Array(vertexCount - (vertexCount % 3));
  for (let i = 0; i < indices.length; i++) indices[i] = i;
  return indices;
}

/**
 * For every input vertex, the input index of the representative it merges into
 * (itself when it starts a new cluster).
 */
function clusterVertices(
  positions: Float32Array,
  min: [number, number, number],
  inverseCellSize: number,
  toleranceSquared: number,
): Uint32Array {
  const vertexCount = positions.length / 3;
  let tableSize = 16;
  while (tableSize < vertexCount * 2) tableSize *= 2;
  const bucketMask = tableSize - 1;
  // Chains of representatives per bucket: bucketHead[bucket] → nextInBucket[rep] → …
  const bucketHead = new Int32Array(tableSize).fill(-1);
  const nextInBucket = new Int32Array(vertexCount);
  const representativeOf = new Uint32Array(vertexCount);
  const [minX, minY, minZ] = min;

  for (let v = 0; v < vertexCount; v++) {
    const x = positions[v * 3],
      y = positions[v * 3 + 1],
      z = positions[v * 3 + 2];
    const gridX = (x - minX) * inverseCellSize;
    const gridY = (y - minY) * inverseCellSize;
    const gridZ = (z - minZ) * inverseCellSize;
    const cellX = Math.floor(gridX),
      cellY = Math.floor(gridY),
      cellZ = Math.floor(gridZ);
    // The second cell per axis to search: the one on the side the point is nearer to.
    const sideX = gridX - cellX < 0.5 ? -1 : 1;
    const sideY = gridY - cellY < 0.5 ? -1 : 1;
    const sideZ = gridZ - cellZ < 0.5 ? -1 : 1;

    let found = -1;
    for (let corner = 0; corner < 8 && found < 0; corner++) {
      const bucket =
        hashCell(corner & 1 ? cellX + sideX : cellX, corner & 2 ? cellY + sideY : cellY, corner & 4 ? cellZ + sideZ : cellZ) & bucketMask;
      for (let rep = bucketHead[bucket]; rep >= 0; rep = nextInBucket[rep]) {
        const dx = positions[rep * 3] - x;
        const dy = positions[rep * 3 + 1] - y;
        const dz = positions[rep * 3 + 2] - z;
        if (dx * dx + dy * dy + dz * dz <= toleranceSquared) {
          found = rep;
          break;
        }
      }
    }

    if (found >= 0) {
      representativeOf[v] = found;
    } else {
      representativeOf[v] = v;
      const bucket = hashCell(cellX, cellY, cellZ) & bucketMask;
      nextInBucket[v] = bucketHead[bucket];
      bucketHead[bucket] = v;
    }
  }
  return representativeOf;
}

/** Integer hash of a grid cell (Teschner et al. 2003 primes). `| 0` wraps huge cells harmlessly: only speed depends on the hash. */
function hashCell(cellX: number, cellY: number, cellZ: number): number {
  return (Math.imul(cellX | 0, 73856093) ^ Math.imul(cellY | 0, 19349663) ^ Math.imul(cellZ | 0, 83492791)) >>> 0;
}

/**
 * Rewrites triangles onto representatives, drops degenerate triangles, and compacts the
 * vertex array to the representatives still in use (kept in input order).
 */
function remapTriangles(positions: Float32Array, cornerIndices: Uint32Array, representativeOf: Uint32Array): IndexedMesh {
  const inputVertexCount = representativeOf.length;
  const keptIndices = new Uint32Array(cornerIndices.length);
  const used = new Uint8Array(inputVertexCount);
  let keptLength = 0;
  for (let t = 0; t < cornerIndices.length; t += 3) {
    const a = representativeOf[cornerIndices[t]];
    const b = representativeOf[cornerIndices[t + 1]];
    const c = representativeOf[cornerIndices[t + 2]];
    if (a === b || b === c || c === a) continue;
    keptIndices[keptLength++] = a;
    keptIndices[keptLength++] = b;
    keptIndices[keptLength++] = c;
    used[a] = 1;
    used[b] = 1;
    used[c] = 1;
  }

  const outputIndexOf = new Uint32Array(inputVertexCount);
  let outputVertexCount = 0;
  for (let v = 0; v < inputVertexCount; v++) {
    if (used[v]) outputIndexOf[v] = outputVertexCount++;
  }
  const weldedPositions = new Float32Array(outputVertexCount * 3);
  for (let v = 0; v < inputVertexCount; v++) {
    if (!used[v]) continue;
    const o = outputIndexOf[v] * 3;
    weldedPositions[o] = positions[v * 3];
    weldedPositions[o + 1] = positions[v * 3 + 1];
    weldedPositions[o + 2] = positions[v * 3 + 2];
  }
  const weldedIndices = new Uint32Array(keptLength);
  for (let i = 0; i < keptLength; i++) weldedIndices[i] = outputIndexOf[keptIndices[i]];
  return { positions: weldedPositions, indices: weldedIndices };
}
