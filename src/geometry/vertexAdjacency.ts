/**
 * The one-ring vertex adjacency, stored as the mesh's own triangles plus corrections: each
 * corner links its vertex to the next corner of its triangle, which on a closed, consistently
 * oriented manifold gives every vertex each of its neighbours exactly once. Where it does not
 * (borders, faces facing the other way, an edge repeated by two triangles), `added` and
 * `repeated` correct it. Each neighbour counts once per vertex, whatever number of triangles
 * share the edge, so uniform averaging over the ring weights every neighbour equally.
 *
 * Why not one list of neighbours per vertex (CSR): that list is as long as the index (24 MB
 * on 2M triangles) and would sit beside the index for as long as the smoothing runs; this
 * keeps 4 bytes per vertex and the few corrections (issue 14). The diffusion walks the
 * triangles (surfaceGaussian.ts); ringOf lists one vertex's neighbours.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { releaseBuffers } from './releaseBuffers.ts';

export interface VertexAdjacency {
  /** The mesh's index (not a copy): triangle t's corners a, b, c link a -> b, b -> c, c -> a. */
  indices: Uint32Array;
  /** Distinct neighbours of each vertex (self excluded). */
  degree: Uint32Array;
  /** Flattened (v, w) pairs: w neighbours v, but no corner links v -> w (a border, a flipped face). */
  added: Uint32Array;
  /** Flattened (v, w) pairs, links to take off: one per link v -> w beyond the first (triangles repeating an edge's direction), and every v -> v (degenerate faces). */
  repeated: Uint32Array;
}

/** Rings longer than this are sorted for the twin search; shorter ones are scanned. */
const SCANNED_RING = 16;

/** @param vertexCount the mesh's, given when its positions were handed away (a detached array reads as empty) */
export function buildVertexAdjacency(mesh: IndexedMesh, vertexCount = Math.floor(mesh.positions.length / 3)): VertexAdjacency {
  const indices = mesh.indices.length % 3 === 0 ? mesh.indices : mesh.indices.subarray(0, mesh.indices.length - (mesh.indices.length % 3));
  const cornerCount = indices.length;

  // For the twin search only, each vertex's linked neighbours in a region of its corner count
  // (a CSR without a list of corners: 36 MB of temporaries on 2M triangles, freed on return).
  const regionStart = new Uint32Array(vertexCount + 1);
  for (let c = 0; c < cornerCount; c++) regionStart[indices[c] + 1]++;
  for (let v = 0; v < vertexCount; v++) regionStart[v + 1] += regionStart[v];
  const linked = new Uint32Array(cornerCount);
  const ringEnd = regionStart.slice(0, vertexCount);
  for (let c = 0; c < cornerCount; c++) {
    const v = indices[c];
    linked[ringEnd[v]++] = indices[c % 3 === 2 ? c - 2 : c + 1];
  }

  // Repeats out of each region, first appearance kept, and recorded.
  const repeated = new PairList();
  const lastSeenBy = new Int32Array(vertexCount).fill(-1);
  for (let v = 0; v < vertexCount; v++) {
    let write = regionStart[v];
    lastSeenBy[v] = v; // a degenerate face's link to itself counts as a repeat
    for (let r = regionStart[v]; r < ringEnd[v]; r++) {
      const w = linked[r];
      if (lastSeenBy[w] !== v) {
        lastSeenBy[w] = v;
        linked[write++] = w;
      } else repeated.push(v, w);
    }
    ringEnd[v] = write;
    if (write - regionStart[v] > SCANNED_RING) linked.subarray(regionStart[v], write).sort();
  }
  releaseBuffers(lastSeenBy);

  // A link u -> w without its twin w -> u: u is a neighbour of w all the same. Each such pair
  // is found once, as a region holds each w once.
  const added = new PairList();
  for (let u = 0; u < vertexCount; u++) {
    for (let r = regionStart[u]; r < ringEnd[u]; r++) {
      const w = linked[r];
      if (!ringHas(linked, regionStart[w], ringEnd[w], u)) added.push(w, u);
    }
  }

  const degree = new Uint32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) degree[v] = ringEnd[v] - regionStart[v];
  const addedPairs = added.array();
  for (let p = 0; p < addedPairs.length; p += 2) degree[addedPairs[p]]++;
  releaseBuffers(regionStart, ringEnd, linked);
  return { indices, degree, added: addedPairs, repeated: repeated.array() };
}

/** The neighbours of `vertex`: its links in triangle order, less those taken off, then the added ones. */
export function ringOf(adjacency: VertexAdjacency, vertex: number): number[] {
  const { indices, added, repeated } = adjacency;
  const ring: number[] = [];
  for (let c = 0; c < indices.length; c++) if (indices[c] === vertex) ring.push(indices[c % 3 === 2 ? c - 2 : c + 1]);
  for (let p = 0; p < repeated.length; p += 2) if (repeated[p] === vertex) ring.splice(ring.lastIndexOf(repeated[p + 1]), 1);
  for (let p = 0; p < added.length; p += 2) if (added[p] === vertex) ring.push(added[p + 1]);
  return ring;
}

function ringHas(linked: Uint32Array, start: number, end: number, vertex: number): boolean {
  if (end - start <= SCANNED_RING) {
    for (let r = start; r < end; r++) if (linked[r] === vertex) return true;
    return false;
  }
  let low = start,
    high = end - 1;
  while (low <= high) {
    const middle = (low + high) >>> 1;
    const value = linked[middle];
    if (value === vertex) return true;
    if (value < vertex) low = middle + 1;
    else high = middle - 1;
  }
  return false;
}

/** (v, w) pairs into a typed array that doubles as it fills. */
class PairList {
  private pairs = new Uint32Array(64);
  private length = 0;

  push(v: number, w: number): void {
    if (this.length + 2 > this.pairs.length) {
      const larger = new Uint32Array(2 * this.pairs.length);
      larger.set(this.pairs);
      releaseBuffers(this.pairs);
      this.pairs = larger;
    }
    this.pairs[this.length++] = v;
    this.pairs[this.length++] = w;
  }

  array(): Uint32Array {
    const pairs = this.pairs.slice(0, this.length);
    releaseBuffers(this.pairs);
    return pairs;
  }
}
