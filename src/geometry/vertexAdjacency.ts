/**
 * One-ring vertex adjacency in compressed sparse row (CSR) form: the neighbours of vertex i
 * are neighbours[offsets[i] .. offsets[i + 1]). Each neighbour appears once per vertex,
 * whatever number of triangles share the edge, so uniform averaging over the ring weights
 * every neighbour equally.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { releaseBuffers } from './releaseBuffers.ts';

export interface VertexAdjacency {
  /** Length vertexCount + 1; offsets[vertexCount] = neighbours.length. */
  offsets: Uint32Array;
  /** Concatenated, duplicate-free neighbour lists (self excluded). */
  neighbours: Uint32Array;
}

export function buildVertexAdjacency(mesh: IndexedMesh): VertexAdjacency {
  const vertexCount = Math.floor(mesh.positions.length / 3);
  const { indices } = mesh;
  const cornerCount = indices.length - (indices.length % 3);

  // The corners at each vertex (CSR), in corner order: one entry per corner, where a list of
  // both other corners per corner would be twice that (48 MB on 2M triangles, issue 14).
  const cornerOffsets = new Uint32Array(vertexCount + 1);
  for (let c = 0; c < cornerCount; c++) cornerOffsets[indices[c] + 1]++;
  for (let v = 0; v < vertexCount; v++) cornerOffsets[v + 1] += cornerOffsets[v];
  const corners = new Uint32Array(cornerCount);
  const fill = cornerOffsets.slice(0, vertexCount);
  for (let c = 0; c < cornerCount; c++) corners[fill[indices[c]]++] = c;
  releaseBuffers(fill);

  // Each corner's two others, the next then the previous, first appearance kept; a "last
  // seen by vertex" marker dedupes without sorting. A closed manifold has exactly one
  // neighbour per corner, so that is the first capacity; borders need a little more.
  const lastSeenBy = new Int32Array(vertexCount).fill(-1);
  const offsets = new Uint32Array(vertexCount + 1);
  let neighbours = new Uint32Array(Math.max(cornerCount, 16));
  let write = 0;
  for (let v = 0; v < vertexCount; v++) {
    offsets[v] = write;
    const end = cornerOffsets[v + 1];
    for (let r = cornerOffsets[v]; r < end; r++) {
      const c = corners[r];
      const k = c % 3;
      const next = indices[k === 2 ? c - 2 : c + 1],
        previous = indices[k === 0 ? c + 2 : c - 1];
      if (next !== v && lastSeenBy[next] !== v) {
        lastSeenBy[next] = v;
        if (write === neighbours.length) neighbours = grown(neighbours);
        neighbours[write++] = next;
      }
      if (previous !== v && lastSeenBy[previous] !== v) {
        lastSeenBy[previous] = v;
        if (write === neighbours.length) neighbours = grown(neighbours);
        neighbours[write++] = previous;
      }
    }
  }
  offsets[vertexCount] = write;
  releaseBuffers(cornerOffsets, corners, lastSeenBy);
  return { offsets, neighbours: write === neighbours.length ? neighbours : neighbours.subarray(0, write) };
}

function grown(array: Uint32Array<ArrayBuffer>): Uint32Array<ArrayBuffer> {
  const larger = new Uint32Array(Math.ceil(array.length * 1.25));
  larger.set(array);
  releaseBuffers(array);
  return larger;
}
