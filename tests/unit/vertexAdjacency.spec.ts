/** CSR one-ring adjacency: unique, symmetric neighbour lists. */

import { test, expect } from '@playwright/test';
import { buildVertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';

test('a tetrahedron has three unique neighbours per vertex', () => {
  const mesh = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]),
    indices: new Uint32Array([0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2]),
  };
  const { offsets, neighbours } = buildVertexAdjacency(mesh);
  expect(Array.from(offsets)).toEqual([0, 3, 6, 9, 12]);
  for (let v = 0; v < 4; v++) {
    const ring = Array.from(neighbours.subarray(offsets[v], offsets[v + 1])).sort();
    expect(ring).toEqual([0, 1, 2, 3].filter((other) => other !== v));
  }
});

test('icosphere rings have valence 5 or 6, no duplicates or self, and are symmetric', () => {
  const sphere = createSphere(1, 3);
  const { offsets, neighbours } = buildVertexAdjacency(sphere);
  const vertexCount = sphere.positions.length / 3;
  const edges = new Set<number>();
  const valenceCounts = new Map<number, number>();
  let duplicateOrSelf = 0;
  for (let v = 0; v < vertexCount; v++) {
    const ring = Array.from(neighbours.subarray(offsets[v], offsets[v + 1]));
    valenceCounts.set(ring.length, (valenceCounts.get(ring.length) ?? 0) + 1);
    if (new Set(ring).size !== ring.length || ring.includes(v)) duplicateOrSelf++;
    for (const other of ring) edges.add(v * vertexCount + other);
  }
  // An expect per vertex is slow: collect, then assert once.
  expect(Object.fromEntries(valenceCounts)).toEqual({ 5: 12, 6: vertexCount - 12 });
  expect(duplicateOrSelf).toBe(0);
  let asymmetric = 0;
  for (const edge of edges) {
    const a = Math.floor(edge / vertexCount),
      b = edge % vertexCount;
    if (!edges.has(b * vertexCount + a)) asymmetric++;
  }
  expect(asymmetric).toBe(0);
  // Closed triangle mesh: E = 3F/2 undirected edges.
  expect(edges.size).toBe(3 * (sphere.indices.length / 3));
});

test('vertices without triangles have empty rings', () => {
  const mesh = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 9, 9, 9]),
    indices: new Uint32Array([0, 1, 2]),
  };
  const { offsets } = buildVertexAdjacency(mesh);
  expect(offsets[4] - offsets[3]).toBe(0);
  expect(offsets[3]).toBe(6);
});

test('a strip with open borders needs more neighbours than corners: each list holds every other corner of the vertex, once', () => {
  // n quads in a row, each split by a diagonal: 2n triangles (6n corners), 4n + 1 edges, so 8n + 2 neighbour entries.
  const n = 40;
  const positions = new Float32Array(2 * (n + 1) * 3);
  for (let i = 0; i <= n; i++) positions.set([i, 0, 0, i, 1, 0], 6 * i);
  const indices: number[] = [];
  for (let i = 0; i < n; i++) indices.push(2 * i, 2 * i + 2, 2 * i + 1, 2 * i + 1, 2 * i + 2, 2 * i + 3);
  const mesh = { positions, indices: new Uint32Array(indices) };
  const { offsets, neighbours } = buildVertexAdjacency(mesh);
  expect(neighbours.length).toBe(8 * n + 2);
  // The sets a plain reading of the definition gives: per corner of v, the next corner and the previous.
  for (let v = 0; v < 2 * (n + 1); v++) {
    const expected: number[] = [];
    for (let c = 0; c < indices.length; c++) {
      if (indices[c] !== v) continue;
      const t = c - (c % 3);
      for (const other of [indices[t + ((c - t + 1) % 3)], indices[t + ((c - t + 2) % 3)]])
        if (other !== v && !expected.includes(other)) expected.push(other);
    }
    const ring = Array.from(neighbours.subarray(offsets[v], offsets[v + 1]));
    expect(ring.length, `vertex ${v}`).toBe(expected.length);
    expect(
      ring.sort((a, b) => a - b),
      `vertex ${v}`,
    ).toEqual(expected.sort((a, b) => a - b));
  }
});

/** Each vertex's neighbours as the definition reads: the other corners of its triangles, sorted. */
function definitionRings(indices: number[], vertexCount: number): number[][] {
  const rings = Array.from({ length: vertexCount }, () => new Set<number>());
  for (let t = 0; t < indices.length; t += 3)
    for (let k = 0; k < 3; k++)
      for (let j = 0; j < 3; j++) if (indices[t + k] !== indices[t + j]) rings[indices[t + k]].add(indices[t + j]);
  return rings.map((ring) => [...ring].sort((a, b) => a - b));
}

test('rings match the definition on a fan of 40 (a sorted long ring), a bowtie (two border fans at one vertex), flipped and repeated faces', () => {
  const fan = (centre: number, first: number, count: number, closed: boolean) =>
    Array.from({ length: closed ? count : count - 1 }, (_, i) => [centre, first + i, first + ((i + 1) % count)]).flat();
  const cases: Record<string, number[]> = {
    'open fan of 40': fan(0, 1, 41, false),
    'closed fan of 40': fan(0, 1, 40, true),
    bowtie: [0, 1, 2, 0, 2, 3, 0, 4, 5, 0, 5, 6],
    'flipped face': [0, 1, 2, 0, 2, 3, 0, 4, 3, 0, 1, 4],
    'repeated and degenerate faces': [0, 1, 2, 0, 1, 2, 2, 1, 3, 3, 3, 1, 0, 2, 4],
  };
  for (const [name, indices] of Object.entries(cases)) {
    const vertexCount = Math.max(...indices) + 1;
    const { offsets, neighbours } = buildVertexAdjacency({
      positions: new Float32Array(3 * vertexCount),
      indices: new Uint32Array(indices),
    });
    const rings = Array.from({ length: vertexCount }, (_, v) => Array.from(neighbours.subarray(offsets[v], offsets[v + 1])));
    expect(
      rings.map((ring) => ring.length),
      name,
    ).toEqual(rings.map((ring) => new Set(ring).size));
    expect(
      rings.map((ring) => [...ring].sort((a, b) => a - b)),
      name,
    ).toEqual(definitionRings(indices, vertexCount));
    expect(offsets[vertexCount], name).toBe(neighbours.length);
  }
});
