/** CSR one-ring adjacency: unique, symmetric neighbour lists. */

import { test, expect } from '@playwright/test';
import { buildVertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { createSphere } from '../../src/geometry/analyticSurfaces.ts';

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
  let valenceFive = 0;
  for (let v = 0; v < vertexCount; v++) {
    const ring = Array.from(neighbours.subarray(offsets[v], offsets[v + 1]));
    expect([5, 6]).toContain(ring.length);
    if (ring.length === 5) valenceFive++;
    expect(new Set(ring).size).toBe(ring.length);
    expect(ring).not.toContain(v);
    for (const other of ring) edges.add(v * vertexCount + other);
  }
  expect(valenceFive).toBe(12);
  for (const edge of edges) {
    const a = Math.floor(edge / vertexCount), b = edge % vertexCount;
    expect(edges.has(b * vertexCount + a)).toBe(true);
  }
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
