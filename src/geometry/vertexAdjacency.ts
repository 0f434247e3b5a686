/**
 * One-ring vertex adjacency in compressed sparse row (CSR) form: the neighbours of vertex i
 * are neighbours[offsets[i] .. offsets[i + 1]). Each neighbour appears once per vertex,
 * whatever number of triangles share the edge, so uniform averaging over the ring weights
 * every neighbour equally. A ring lists the vertex's next corners in triangle order, then
 * the neighbours only a previous corner reaches (borders); rings of more than 16 are sorted.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { releaseBuffers } from './releaseBuffers.ts';

export interface VertexAdjacency {
  /** Length vertexCount + 1; offsets[vertexCount] = neighbours.length. */
  offsets: Uint32Array;
  /** Concatenated, duplicate-free neighbour lists (self excluded). */
  neighbours: Uint32Array;
}

/** Rings longer than this are sorted for the twin search; shorter ones are scanned. */
const SCANNED_RING = 16;

export function buildVertexAdjacency(mesh: IndexedMesh): VertexAdjacency {
  const vertexCount = Math.floor(mesh.positions.length / 3);
  const { indices } = mesh;
  const cornerCount = indices.length - (indices.length % 3);

  // Each vertex gets a region of its corner count + 1 entries, filled with the next corner of
  // each of its corners: on a closed, consistently oriented manifold that is the whole ring,
  // each neighbour once. The + 1 is room for the neighbour a border fan adds. No list of
  // corners per vertex and no second copy of the lists are made: 28 MB on 2M triangles where
  // those took 64 (issue 14).
  const regionStart = new Uint32Array(vertexCount + 1);
  for (let c = 0; c < cornerCount; c++) regionStart[indices[c] + 1]++;
  for (let v = 0; v < vertexCount; v++) regionStart[v + 1] += regionStart[v] + 1;
  const neighbours = new Uint32Array(regionStart[vertexCount]);
  const ringEnd = regionStart.slice(0, vertexCount);
  for (let c = 0; c < cornerCount; c++) {
    const v = indices[c];
    const next = indices[c % 3 === 2 ? c - 2 : c + 1];
    if (next !== v) neighbours[ringEnd[v]++] = next;
  }

  // Duplicates (an edge two same-facing triangles share) out, first appearance kept.
  const lastSeenBy = new Int32Array(vertexCount).fill(-1);
  for (let v = 0; v < vertexCount; v++) {
    let write = regionStart[v];
    for (let r = regionStart[v]; r < ringEnd[v]; r++) {
      const w = neighbours[r];
      if (lastSeenBy[w] !== v) {
        lastSeenBy[w] = v;
        neighbours[write++] = w;
      }
    }
    ringEnd[v] = write;
    if (write - regionStart[v] > SCANNED_RING) neighbours.subarray(regionStart[v], write).sort();
  }
  releaseBuffers(lastSeenBy);

  // An edge u -> w without its twin w -> u (a border, or faces facing opposite ways): u is
  // also a neighbour of w. Each such pair is found once, as rings hold each w once.
  let missing = new Uint32Array(1024);
  let missingCount = 0;
  for (let u = 0; u < vertexCount; u++) {
    for (let r = regionStart[u]; r < ringEnd[u]; r++) {
      const w = neighbours[r];
      if (ringHas(neighbours, regionStart[w], ringEnd[w], u)) continue;
      if (2 * missingCount + 2 > missing.length) missing = doubled(missing);
      missing[2 * missingCount] = w;
      missing[2 * missingCount + 1] = u;
      missingCount++;
    }
  }
  // Into the room each region keeps; what does not fit (a vertex on two border fans) overflows.
  const overflow: [number, number][] = [];
  for (let m = 0; m < missingCount; m++) {
    const w = missing[2 * m],
      u = missing[2 * m + 1];
    if (ringEnd[w] < regionStart[w + 1]) neighbours[ringEnd[w]++] = u;
    else overflow.push([w, u]);
  }
  releaseBuffers(missing);

  if (overflow.length > 0) return withOverflow(regionStart, ringEnd, neighbours, overflow);
  // Regions packed to the front, in place (each ring fits its region, so no write overtakes a
  // read); the region starts become the offsets.
  let write = 0;
  for (let v = 0; v < vertexCount; v++) {
    const start = regionStart[v];
    regionStart[v] = write;
    if (write !== start) neighbours.copyWithin(write, start, ringEnd[v]);
    write += ringEnd[v] - start;
  }
  regionStart[vertexCount] = write;
  releaseBuffers(ringEnd);
  return { offsets: regionStart, neighbours: write === neighbours.length ? neighbours : neighbours.subarray(0, write) };
}

function ringHas(neighbours: Uint32Array, start: number, end: number, vertex: number): boolean {
  if (end - start <= SCANNED_RING) {
    for (let r = start; r < end; r++) if (neighbours[r] === vertex) return true;
    return false;
  }
  let low = start,
    high = end - 1;
  while (low <= high) {
    const middle = (low + high) >>> 1;
    const value = neighbours[middle];
    if (value === vertex) return true;
    if (value < vertex) low = middle + 1;
    else high = middle - 1;
  }
  return false;
}

/** The rare case of rings longer than their regions: a new array, each ring followed by its overflow. */
function withOverflow(
  regionStart: Uint32Array,
  ringEnd: Uint32Array,
  neighbours: Uint32Array,
  overflow: [number, number][],
): VertexAdjacency {
  const vertexCount = ringEnd.length;
  overflow.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  let total = overflow.length;
  for (let v = 0; v < vertexCount; v++) total += ringEnd[v] - regionStart[v];
  const packed = new Uint32Array(total);
  const offsets = new Uint32Array(vertexCount + 1);
  let write = 0;
  let o = 0;
  for (let v = 0; v < vertexCount; v++) {
    offsets[v] = write;
    packed.set(neighbours.subarray(regionStart[v], ringEnd[v]), write);
    write += ringEnd[v] - regionStart[v];
    for (; o < overflow.length && overflow[o][0] === v; o++) packed[write++] = overflow[o][1];
  }
  offsets[vertexCount] = write;
  releaseBuffers(regionStart, ringEnd, neighbours);
  return { offsets, neighbours: packed };
}

function doubled(array: Uint32Array<ArrayBuffer>): Uint32Array<ArrayBuffer> {
  const larger = new Uint32Array(2 * array.length);
  larger.set(array);
  releaseBuffers(array);
  return larger;
}
