/**
 * The two-level surface Gaussian (twoLevelGaussian.ts, loaded), taken for a wide sigma on a big
 * mesh: still the Gaussian exp(-sigma² k² / 2), thin parts still do not leak, it agrees with
 * the series on the mesh, and degenerate inputs still give unit, finite normals.
 */

import { test, expect } from '@playwright/test';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import {
  applySurfaceGaussian,
  loadTwoLevelPath,
  surfaceGaussianOperator,
  takesTwoLevel,
  type SurfaceGaussianOperator,
} from '../../src/geometry/surfaceGaussian.ts';
import { prepareMesh, recomputeSmoothedNormals, smoothingWidths } from '../../src/geometry/prepareMesh.ts';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { buildVertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { computeOneRingNormals } from '../../src/geometry/vertexNormals.ts';
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';
import { allUnitAndFinite, angleStatsDegrees } from './support.ts';

/** A height field z = height(x, y) over the unit square, n x n squares with alternating diagonals. */
function createGrid(n: number, height: (x: number, y: number) => number = () => 0): IndexedMesh {
  const positions = new Float32Array((n + 1) * (n + 1) * 3);
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) positions.set([i / n, j / n, height(i / n, j / n)], 3 * (j * (n + 1) + i));
  const indices = new Uint32Array(6 * n * n);
  for (let j = 0, p = 0; j < n; j++)
    for (let i = 0; i < n; i++, p += 6) {
      const a = j * (n + 1) + i,
        b = a + 1,
        c = a + n + 1,
        d = c + 1;
      indices.set((i + j) % 2 === 0 ? [a, b, d, a, d, c] : [a, b, c, b, d, c], p);
    }
  return { positions, indices };
}

test.beforeAll(loadTwoLevelPath);

// The app takes the two-level path from 32M vertex-products of the series and 100k vertices
// (a 640k-triangle mesh at the default sigma stays on the series); these meshes are smaller, to stay quick.
const operatorOf = (mesh: IndexedMesh): SurfaceGaussianOperator => ({
  ...surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh)),
  twoLevelFrom: { work: 0, vertices: 0 },
});
/** The same operator without the positions: the series on the mesh. */
const fineOnly = (operator: SurfaceGaussianOperator): SurfaceGaussianOperator => ({ ...operator, positions: undefined, coarse: undefined });

test('the two-level path attenuates a sinusoidal field by exp(-sigma² k² / 2): three wavenumbers, two directions, within 5 %', () => {
  const plane = createGrid(400);
  const operator = operatorOf(plane);
  const vertexCount = plane.positions.length / 3;
  const sigma = 0.04; // 16 edges: a series of degree ~90 on the mesh
  const margin = 5 * sigma;
  const lines: string[] = [];
  for (const sigmaK of [0.5, 1, 1.5])
    for (const [dx, dy] of [
      [1, 0],
      [Math.SQRT1_2, Math.SQRT1_2],
    ]) {
      const k = sigmaK / sigma;
      const wave = (v: number) => Math.sin(k * (dx * plane.positions[3 * v] + dy * plane.positions[3 * v + 1]));
      const field = new Float32Array(vertexCount * 3);
      for (let v = 0; v < vertexCount; v++) field.set([wave(v), 0, 1], 3 * v);
      const smoothed = applySurfaceGaussian(field, operator, sigma);
      expect(operator.coarse, 'the two-level path is taken').toBeDefined();
      let projection = 0,
        norm = 0,
        constantError = 0;
      for (let v = 0; v < vertexCount; v++) {
        const x = plane.positions[3 * v],
          y = plane.positions[3 * v + 1];
        if (Math.min(x, y, 1 - x, 1 - y) < margin) continue;
        projection += smoothed[3 * v] * wave(v);
        norm += wave(v) ** 2;
        constantError = Math.max(constantError, Math.abs(smoothed[3 * v + 2] - 1));
      }
      expect(constantError).toBeLessThan(2e-3);
      const measured = projection / norm,
        expected = Math.exp(-(sigmaK * sigmaK) / 2);
      lines.push(`sigma k ${sigmaK}, ${dy === 0 ? 'along x' : 'diagonal'}: ${measured.toFixed(4)} vs ${expected.toFixed(4)}`);
      expect(Math.abs(measured / expected - 1), lines[lines.length - 1]).toBeLessThan(0.05);
    }
  console.log(`two-level, 320k triangles, ${operator.coarse!.grid.memberCount.length} clusters:\n${lines.join('\n')}`);
});

/** A closed slab 1 x 1 x thickness: n x n squares on its two faces, one row across its rim. */
function createThinSlab(n: number, thickness: number): IndexedMesh {
  const positions: number[] = [];
  const indices: number[] = [];
  const quad = (a: number[], b: number[], c: number[], d: number[]) => {
    const first = positions.length / 3;
    positions.push(...a, ...b, ...c, ...d);
    indices.push(first, first + 1, first + 2, first, first + 2, first + 3);
  };
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const [x0, x1, y0, y1] = [i / n, (i + 1) / n, j / n, (j + 1) / n];
      quad([x0, y0, thickness], [x1, y0, thickness], [x1, y1, thickness], [x0, y1, thickness]);
      quad([x0, y0, 0], [x0, y1, 0], [x1, y1, 0], [x1, y0, 0]);
    }
  for (let i = 0; i < n; i++) {
    const [s0, s1] = [i / n, (i + 1) / n];
    quad([s0, 0, 0], [s1, 0, 0], [s1, 0, thickness], [s0, 0, thickness]);
    quad([s1, 1, 0], [s0, 1, 0], [s0, 1, thickness], [s1, 1, thickness]);
    quad([0, s1, 0], [0, s0, 0], [0, s0, thickness], [0, s1, thickness]);
    quad([1, s0, 0], [1, s1, 0], [1, s1, thickness], [1, s0, thickness]);
  }
  return weldVertices(new Float32Array(positions), new Uint32Array(indices));
}

test('thin parts do not leak on the two-level path: the faces of a slab thinner than a cell keep their normals', () => {
  const thickness = 0.01;
  const slab = createThinSlab(200, thickness);
  const operator = operatorOf(slab);
  const sigma = 0.05; // 5x the thickness, 10 edges
  const smoothed = computeSmoothedNormals(slab, { sigma, detailSigma: 0 }, { operator });
  expect(operator.coarse, 'the two-level path is taken').toBeDefined();
  expect(operator.coarse!.grid.cellSize).toBeGreaterThan(thickness); // cells hold both faces
  let worst = 0,
    checked = 0;
  for (let v = 0; v < smoothed.length / 3; v++) {
    const [x, y, z] = [slab.positions[3 * v], slab.positions[3 * v + 1], slab.positions[3 * v + 2]];
    if (Math.min(x, 1 - x, y, 1 - y) < 4 * sigma) continue;
    const outward = z > thickness / 2 ? 1 : -1;
    worst = Math.max(worst, (Math.acos(Math.min(1, outward * smoothed[3 * v + 2])) * 180) / Math.PI);
    checked++;
  }
  console.log(
    `two-level thin slab (thickness ${thickness}, sigma ${sigma}): ${checked} vertices, largest angle to the face normal ${worst.toFixed(3)}°`,
  );
  expect(checked).toBeGreaterThan(20000);
  expect(worst).toBeLessThan(1);
});

test('the two-level path agrees with the series on the mesh: a curved height field, mean angle below 0.5 degrees', () => {
  // bumps of 0.1 across and 0.02 high: the normals swing by about 50 degrees
  const surface = createGrid(300, (x, y) => 0.02 * Math.sin(10 * Math.PI * x) * Math.sin(10 * Math.PI * y));
  const operator = operatorOf(surface);
  const lines: string[] = [];
  for (const sigma of [0.03, 0.06]) {
    const twoLevel = computeSmoothedNormals(surface, { sigma, detailSigma: 0 }, { operator });
    expect(operator.coarse, `the two-level path is taken at sigma ${sigma}`).toBeDefined();
    const fine = computeSmoothedNormals(surface, { sigma, detailSigma: 0 }, { operator: fineOnly(operator) });
    // away from the border, where both cut the Gaussian off differently
    const inner = (normals: Float32Array) => {
      const kept: number[] = [];
      for (let v = 0; v < normals.length / 3; v++) {
        const x = surface.positions[3 * v],
          y = surface.positions[3 * v + 1];
        if (Math.min(x, y, 1 - x, 1 - y) >= 4 * sigma) kept.push(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
      }
      return new Float32Array(kept);
    };
    const stats = angleStatsDegrees(inner(twoLevel), inner(fine));
    lines.push(`sigma ${sigma}: mean ${stats.mean.toFixed(3)}°, max ${stats.max.toFixed(3)}°`);
    expect(stats.mean, lines[lines.length - 1]).toBeLessThan(0.5);
  }
  console.log(`two-level against the series, 180k triangles: ${lines.join('; ')}`);
});

test('degenerate inputs on the two-level path: unit, finite normals; progress rises to 1', () => {
  const plane = createGrid(200);
  const base = plane.positions.length / 3;
  // beside the plane: isolated vertices, coincident opposite triangles (their sums cancel),
  // a collinear fan, a degenerate (a, b, a) edge and a repeated triangle
  const extra = [5, 5, 5, 2, 0, 0, 3, 0, 0, 4, 0, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1];
  const positions = new Float32Array([...plane.positions, ...extra]);
  const e = (i: number) => base + i;
  const indices = new Uint32Array([
    ...plane.indices,
    e(1),
    e(2),
    e(3),
    e(4),
    e(5),
    e(6),
    e(4),
    e(6),
    e(5),
    e(4),
    e(5),
    e(4),
    0,
    1,
    202,
    0,
    1,
    202,
  ]);
  const mesh: IndexedMesh = { positions, indices };
  const operator = operatorOf(mesh);
  for (const sigma of [0.1, 0.3]) {
    const fractions: number[] = [];
    const smoothed = computeSmoothedNormals(mesh, { sigma, detailSigma: sigma / 4 }, { operator, onProgress: (f) => fractions.push(f) });
    expect(operator.coarse, `the two-level path is taken at sigma ${sigma}`).toBeDefined();
    expect(allUnitAndFinite(smoothed)).toBe(true);
    // finite before the normalisation too: the fan's clusters have no other within reach
    expect(applySurfaceGaussian(computeOneRingNormals(mesh), operator, sigma).every(Number.isFinite)).toBe(true);
    expect(fractions[fractions.length - 1]).toBe(1);
    for (let i = 1; i < fractions.length; i++) expect(fractions[i]).toBeGreaterThanOrEqual(fractions[i - 1]);
  }
});

test('a big mesh smoothed on the two-level path without its adjacency gives what a recompute with the adjacency gives', () => {
  const torus = createTorus(1, 0.4, 800, 800); // 640k vertices: as the app chooses, without twoLevelFrom
  const setting = { sigma: 10, detailSigma: 0 }; // per cent of the radius: 19 RMS edges
  const prepared = prepareMesh(torus.positions, torus.indices, setting, undefined, undefined, undefined, false, 1);
  const sigma = smoothingWidths(setting, prepared.radius).sigma;
  expect(takesTwoLevel(surfaceGaussianOperator(prepared.positions, buildVertexAdjacency(prepared)), sigma)).toBe(true);
  expect(Array.from(recomputeSmoothedNormals(prepared, setting))).toEqual(Array.from(prepared.smoothedNormals));
});
