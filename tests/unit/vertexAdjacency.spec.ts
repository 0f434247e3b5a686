/**
 * The one-ring adjacency (the mesh's links plus corrections): unique, symmetric rings that
 * match the definition, and a diffusion over it equal to a plain average over those rings.
 */

import { test, expect } from '@playwright/test';
import { buildVertexAdjacency, ringOf, type VertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { applySurfaceLaplacian, surfaceGaussianOperator } from '../../src/geometry/surfaceGaussian.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';

const rings = (adjacency: VertexAdjacency) => Array.from({ length: adjacency.degree.length }, (_, v) => ringOf(adjacency, v));
const sorted = (values: number[]) => [...values].sort((a, b) => a - b);

/** Each vertex's neighbours as the definition reads: the other corners of its triangles, sorted. */
function definitionRings(indices: ArrayLike<number>, vertexCount: number): number[][] {
  const sets = Array.from({ length: vertexCount }, () => new Set<number>());
  for (let t = 0; t + 2 < indices.length; t += 3)
    for (let k = 0; k < 3; k++) for (let j = 0; j < 3; j++) if (indices[t + k] !== indices[t + j]) sets[indices[t + k]].add(indices[t + j]);
  return sets.map((set) => sorted([...set]));
}

const fan = (centre: number, first: number, count: number, closed: boolean) =>
  Array.from({ length: closed ? count : count - 1 }, (_, i) => [centre, first + i, first + ((i + 1) % count)]).flat();
const MESHES: Record<string, number[]> = {
  tetrahedron: [0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2],
  'open fan of 40 (a sorted long ring)': fan(0, 1, 41, false),
  'closed fan of 40': fan(0, 1, 40, true),
  'bowtie (two border fans at one vertex)': [0, 1, 2, 0, 2, 3, 0, 4, 5, 0, 5, 6],
  'a flipped face': [0, 1, 2, 0, 2, 3, 0, 4, 3, 0, 1, 4],
  'repeated and degenerate faces': [0, 1, 2, 0, 1, 2, 2, 1, 3, 3, 3, 1, 0, 2, 4],
  'a strip with open borders': Array.from({ length: 40 }, (_, i) => [2 * i, 2 * i + 2, 2 * i + 1, 2 * i + 1, 2 * i + 2, 2 * i + 3]).flat(),
  'an unused vertex': [0, 1, 2, 2, 1, 3],
};
const meshOf = (indices: number[], extraVertices = 0) => {
  const vertexCount = Math.max(...indices) + 1 + extraVertices;
  return { positions: new Float32Array(3 * vertexCount), indices: new Uint32Array(indices) };
};

test('rings match the definition, each neighbour once, and the degree counts them', () => {
  for (const [name, indices] of Object.entries(MESHES)) {
    const mesh = meshOf(indices, name === 'an unused vertex' ? 1 : 0);
    const vertexCount = mesh.positions.length / 3;
    const adjacency = buildVertexAdjacency(mesh);
    const found = rings(adjacency);
    expect(
      found.map((ring) => ring.length),
      name,
    ).toEqual(found.map((ring) => new Set(ring).size));
    expect(found.map(sorted), name).toEqual(definitionRings(indices, vertexCount));
    expect(Array.from(adjacency.degree), name).toEqual(found.map((ring) => ring.length));
  }
});

test('a closed, consistently oriented mesh needs no corrections; an open strip adds one neighbour per border vertex', () => {
  const sphere = createSphere(1, 3);
  const adjacency = buildVertexAdjacency(sphere);
  expect(adjacency.added.length + adjacency.repeated.length).toBe(0);
  const valences = new Map<number, number>();
  for (const degree of adjacency.degree) valences.set(degree, (valences.get(degree) ?? 0) + 1);
  expect(Object.fromEntries(valences)).toEqual({ 5: 12, 6: sphere.positions.length / 3 - 12 });
  // the strip: 2n triangles, 4n + 1 edges, so 8n + 2 ring entries where the links give 6n
  const strip = buildVertexAdjacency(meshOf(MESHES['a strip with open borders']));
  expect(strip.degree.reduce((sum, d) => sum + d, 0)).toBe(8 * 40 + 2);
  expect(strip.added.length / 2).toBe(2 * 40 + 2);
});

test('the surface Laplacian over the adjacency equals h_i (v_i - ring mean) over the definition rings', () => {
  for (const [name, indices] of Object.entries(MESHES)) {
    const unplaced = meshOf(indices, 1);
    const mesh = { ...unplaced, positions: Float32Array.from(unplaced.positions, (_, i) => Math.sin(2.3 * i + 1)) };
    const vertexCount = mesh.positions.length / 3;
    const operator = surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
    const values = Float32Array.from({ length: vertexCount * 3 }, (_, i) => Math.sin(1.7 * i + 0.3));
    const product = applySurfaceLaplacian(values, operator);
    const rings = definitionRings(indices, vertexCount);
    // h_i from the rings, capped as the operator caps it (4x the mean)
    const p = mesh.positions;
    const scales = rings.map((ring, v) => {
      const squared = ring.reduce(
        (sum, w) => sum + (p[3 * v] - p[3 * w]) ** 2 + (p[3 * v + 1] - p[3 * w + 1]) ** 2 + (p[3 * v + 2] - p[3 * w + 2]) ** 2,
        0,
      );
      return ring.length > 0 && squared > 0 ? (4 * ring.length) / squared : 0;
    });
    const positive = scales.filter((h) => h > 0);
    const cap = (4 * positive.reduce((sum, h) => sum + h, 0)) / positive.length;
    let worst = 0;
    rings.forEach((ring, v) => {
      const h = Math.min(scales[v], cap);
      for (let c = 0; c < 3; c++) {
        const mean = ring.length > 0 ? ring.reduce((sum, w) => sum + values[3 * w + c], 0) / ring.length : values[3 * v + c];
        worst = Math.max(worst, Math.abs(product[3 * v + c] - h * (values[3 * v + c] - mean)) / Math.max(1, h));
      }
    });
    expect(worst, name).toBeLessThan(1e-4);
  }
});
