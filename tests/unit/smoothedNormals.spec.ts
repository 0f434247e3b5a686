/**
 * Smoothed normals n_s (heat diffusion of one-ring normals): sigma = 0 matches the seed,
 * smooth surfaces are preserved, detail grows with sigma, and the diffusion has the
 * intended Gaussian width.
 */

import { test, expect } from '@playwright/test';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import { diffuseVertexValues, diffusionStepsForSigma } from '../../src/geometry/diffuseVertexValues.ts';
import { computeOneRingNormals, computeShadingNormals } from '../../src/geometry/vertexNormals.ts';
import { buildVertexAdjacency, ringOf, type VertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { createBumpyShape } from '../../src/models/bumpyShape.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { meanEdgeLength } from '../../src/geometry/meshMetrics.ts';
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';
import { allUnitAndFinite, angleStatsDegrees, loadObj, meanDifferenceLength, missingModelMessage, modelPath } from './support.ts';

/** A scalar per vertex, diffused as the x of xyz vectors whose y and z are 0. */
function diffuseScalars(values: Float32Array, adjacency: VertexAdjacency, steps: number): Float32Array {
  const vectors = new Float32Array(values.length * 3);
  values.forEach((value, v) => (vectors[3 * v] = value));
  const diffused = diffuseVertexValues(vectors, adjacency, steps);
  return Float32Array.from({ length: values.length }, (_, v) => diffused[3 * v]);
}

const SIGMAS = [0, 1, 2, 4];
const DEFAULT_SIGMA = 2;

test('sigma = 0 returns the one-ring normals exactly', () => {
  const mesh = createBumpyShape(4);
  const oneRing = computeOneRingNormals(mesh);
  const smoothed = computeSmoothedNormals(mesh, 0);
  expect(smoothed).not.toBe(oneRing);
  expect(Array.from(smoothed)).toEqual(Array.from(oneRing));
});

test('smoothed normals of a fine sphere stay close to the analytic normals', () => {
  const sphere = createSphere(1, 5);
  for (const sigma of [2, 4]) {
    const stats = angleStatsDegrees(computeSmoothedNormals(sphere, sigma), sphere.normals);
    console.log(`sphere level 5, sigma ${sigma}: mean ${stats.mean.toFixed(4)}°, max ${stats.max.toFixed(4)}°`);
    expect(stats.mean).toBeLessThan(1);
    expect(stats.max).toBeLessThan(3);
  }
});

test('smoothing actually smooths: the error a noisy sphere adds over the clean sphere shrinks with sigma', () => {
  const sphere = createSphere(1, 5);
  const noisy = sphere.positions.slice();
  // Deterministic radial noise of ±10 % of the edge length (edge ≈ 0.038 at level 5).
  for (let o = 0; o < noisy.length; o += 3) {
    const scale = 1 + 0.004 * Math.sin(o * 12.9898);
    noisy[o] *= scale;
    noisy[o + 1] *= scale;
    noisy[o + 2] *= scale;
  }
  const noisyMesh = { positions: noisy, indices: sphere.indices };
  // The clean sphere's own error (the small bias of uniform weights on the slightly
  // irregular icosphere, growing with sigma) is subtracted: what remains is noise.
  const meanError = (mesh: IndexedMesh, sigma: number) => angleStatsDegrees(computeSmoothedNormals(mesh, sigma), sphere.normals).mean;
  const sigmas = [0, 1, 2, 4];
  const noiseErrors = sigmas.map((sigma) => meanError(noisyMesh, sigma) - meanError(sphere, sigma));
  console.log(
    `noisy sphere, mean angle added by the noise for sigma ${sigmas.join('/')}: ${noiseErrors.map((e) => e.toFixed(3)).join(', ')}°`,
  );
  expect(noiseErrors[0]).toBeGreaterThan(1);
  for (let i = 1; i < noiseErrors.length; i++) expect(noiseErrors[i]).toBeLessThan(noiseErrors[i - 1]);
  expect(noiseErrors[noiseErrors.length - 1]).toBeLessThan(0.1);
});

test('results are unit length and finite, also for isolated vertices and degenerate fans', () => {
  const mesh = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 2, 0, 0, 3, 0, 0, 4, 0, 0]),
    indices: new Uint32Array([0, 1, 2, 4, 5, 6]),
  };
  for (const sigma of [0, 0.5, 2]) expect(allUnitAndFinite(computeSmoothedNormals(mesh, sigma))).toBe(true);
  // Two opposite coincident triangles: diffused sums cancel; falls back to one-ring normal.
  const sheet = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
    indices: new Uint32Array([0, 1, 2, 0, 2, 1]),
  };
  expect(allUnitAndFinite(computeSmoothedNormals(sheet, 2))).toBe(true);
  expect(() => computeSmoothedNormals(sheet, -1)).toThrow(RangeError);
  expect(() => computeSmoothedNormals(sheet, NaN)).toThrow(RangeError);
});

test('progress is reported once per diffusion step and ends at 1', () => {
  const mesh = createSphere(1, 2);
  for (const [sigma, expectedSteps] of [
    [2, 8],
    [1.5, 5],
    [0, 1],
  ] as const) {
    const fractions: number[] = [];
    computeSmoothedNormals(mesh, sigma, { onProgress: (fraction) => fractions.push(fraction) });
    // sigma 1.5 → 2·1.5² = 4.5 steps: 4 full and 1 partial.
    expect(fractions.length, `sigma ${sigma}`).toBe(expectedSteps);
    expect(fractions[fractions.length - 1]).toBe(1);
    for (let i = 1; i < fractions.length; i++) expect(fractions[i]).toBeGreaterThan(fractions[i - 1]);
  }
});

test('reusing a given adjacency and one-ring normals gives the same result', () => {
  const mesh = createBumpyShape(3);
  const direct = computeSmoothedNormals(mesh, 2.5);
  const reused = computeSmoothedNormals(mesh, 2.5, {
    adjacency: buildVertexAdjacency(mesh),
    oneRingNormals: computeOneRingNormals(mesh),
  });
  expect(Array.from(reused)).toEqual(Array.from(direct));
});

/** Measures mean |n − n_s| for each sigma and checks that it grows and is clearly non-zero. */
function checkDetailGrowsWithSigma(name: string, mesh: IndexedMesh): void {
  const shadingNormals = computeShadingNormals(mesh);
  const adjacency = buildVertexAdjacency(mesh);
  const oneRingNormals = computeOneRingNormals(mesh);
  const means = SIGMAS.map((sigma) =>
    meanDifferenceLength(shadingNormals, computeSmoothedNormals(mesh, sigma, { adjacency, oneRingNormals })),
  );
  console.log(`${name}: mean |n - n_s| for sigma ${SIGMAS.join('/')}: ${means.map((m) => m.toFixed(4)).join(', ')}`);
  for (let i = 1; i < means.length; i++) expect(means[i], `sigma ${SIGMAS[i]}`).toBeGreaterThan(means[i - 1]);
  expect(means[SIGMAS.indexOf(DEFAULT_SIGMA)]).toBeGreaterThan(0.05);
}

test('on the bumpy default shape, mean |n - n_s| grows with sigma and is clearly above zero at sigma 2', () => {
  checkDetailGrowsWithSigma('bumpy shape (level 6)', createBumpyShape());
});

test('on armadillo.obj, mean |n - n_s| grows with sigma and is clearly above zero at sigma 2', () => {
  const path = modelPath('armadillo.obj');
  test.skip(path === null, missingModelMessage('armadillo.obj'));
  const raw = loadObj(path!);
  checkDetailGrowsWithSigma('armadillo', weldVertices(raw.positions, raw.indices));
});

/**
 * A flat patch of equilateral triangles (edge length 1): rows of points offset by half an
 * edge on alternate rows, so every interior vertex has 6 neighbours at distance 1.
 */
function createTriangularGrid(size: number): { mesh: IndexedMesh; indexOf: (column: number, row: number) => number } {
  const positions = new Float32Array(size * size * 3);
  const rowHeight = Math.sqrt(3) / 2;
  const indexOf = (column: number, row: number) => row * size + column;
  for (let row = 0; row < size; row++) {
    for (let column = 0; column < size; column++) {
      const o = indexOf(column, row) * 3;
      positions[o] = column + (row % 2) * 0.5;
      positions[o + 1] = row * rowHeight;
    }
  }
  const indices: number[] = [];
  for (let row = 0; row + 1 < size; row++) {
    for (let column = 0; column + 1 < size; column++) {
      const a = indexOf(column, row),
        b = indexOf(column + 1, row);
      const c = indexOf(column, row + 1),
        d = indexOf(column + 1, row + 1);
      if (row % 2 === 0) indices.push(a, b, c, b, d, c);
      else indices.push(a, b, d, a, d, c);
    }
  }
  return { mesh: { positions, indices: new Uint32Array(indices) }, indexOf };
}

test('diffusing a delta on a regular triangulation gives per-axis variance sigma² (in edge lengths)', () => {
  const size = 81;
  const { mesh, indexOf } = createTriangularGrid(size);
  const adjacency = buildVertexAdjacency(mesh);
  const centre = indexOf(40, 40);
  // The construction really is the regular triangulation: interior valence 6, edges of 1.
  expect(adjacency.degree[centre]).toBe(6);
  expect(ringOf(adjacency, centre).length).toBe(6);
  for (const n of ringOf(adjacency, centre)) {
    expect(
      Math.hypot(mesh.positions[n * 3] - mesh.positions[centre * 3], mesh.positions[n * 3 + 1] - mesh.positions[centre * 3 + 1]),
    ).toBeCloseTo(1, 5);
  }

  const centreX = mesh.positions[centre * 3],
    centreY = mesh.positions[centre * 3 + 1];
  for (const sigma of [0.5, 1, 1.5, 2, 3, 4]) {
    const delta = new Float32Array(size * size);
    delta[centre] = 1;
    const diffused = diffuseScalars(delta, adjacency, diffusionStepsForSigma(sigma));
    let mass = 0,
      varianceX = 0,
      varianceY = 0,
      meanX = 0,
      meanY = 0;
    for (let v = 0; v < size * size; v++) {
      const dx = mesh.positions[v * 3] - centreX,
        dy = mesh.positions[v * 3 + 1] - centreY;
      mass += diffused[v];
      meanX += diffused[v] * dx;
      meanY += diffused[v] * dy;
      varianceX += diffused[v] * dx * dx;
      varianceY += diffused[v] * dy * dy;
    }
    varianceX /= mass;
    varianceY /= mass;
    console.log(
      `grid delta, sigma ${sigma}: variance x ${varianceX.toFixed(4)}, y ${varianceY.toFixed(4)}, expected ${(sigma * sigma).toFixed(4)}`,
    );
    expect(mass).toBeCloseTo(1, 4);
    expect(Math.abs(meanX / mass)).toBeLessThan(1e-4);
    expect(Math.abs(meanY / mass)).toBeLessThan(1e-4);
    expect(Math.abs(varianceX / (sigma * sigma) - 1)).toBeLessThan(0.15);
    expect(Math.abs(varianceY / (sigma * sigma) - 1)).toBeLessThan(0.15);
  }
});

test('on an icosphere (uneven edges), the kernel width is sigma × mean edge length', () => {
  const sphere = createSphere(1, 6);
  const adjacency = buildVertexAdjacency(sphere);
  const edge = meanEdgeLength(sphere);
  const vertexCount = sphere.positions.length / 3;
  /** Per-axis variance of a diffused delta at `centre`, over (sigma · mean edge)². */
  const varianceRatio = (centre: number, sigma: number): number => {
    const delta = new Float32Array(vertexCount);
    delta[centre] = 1;
    const diffused = diffuseScalars(delta, adjacency, diffusionStepsForSigma(sigma));
    const c = centre * 3;
    let mass = 0,
      radialMoment = 0;
    for (let v = 0; v < vertexCount; v++) {
      if (diffused[v] === 0) continue;
      const o = v * 3;
      const cosine =
        sphere.normals[o] * sphere.normals[c] +
        sphere.normals[o + 1] * sphere.normals[c + 1] +
        sphere.normals[o + 2] * sphere.normals[c + 2];
      const geodesic = Math.acos(Math.min(1, cosine));
      mass += diffused[v];
      radialMoment += diffused[v] * geodesic * geodesic;
    }
    // A 2D Gaussian's mean squared (geodesic) radius is twice its per-axis variance.
    return radialMoment / mass / 2 / (sigma * edge) ** 2;
  };
  for (const sigma of [2, 4]) {
    // Ordinary (valence-6) vertices, near and far from the icosahedron's corners.
    for (const centre of [1000, 20000, 40000]) {
      const ratio = varianceRatio(centre, sigma);
      console.log(`icosphere level 6, vertex ${centre} (valence 6), sigma ${sigma}: variance / (sigma · mean edge)² = ${ratio.toFixed(3)}`);
      expect(Math.abs(ratio - 1)).toBeLessThan(0.15);
    }
    // The 12 valence-5 vertices are cone points: uniform weights give a narrower kernel
    // there (measured ratio ≈ 0.77, i.e. sigma about 12 % smaller). A known, local limit.
    const coneRatio = varianceRatio(0, sigma);
    console.log(`icosphere level 6, vertex 0 (valence 5), sigma ${sigma}: variance / (sigma · mean edge)² = ${coneRatio.toFixed(3)}`);
    expect(coneRatio).toBeGreaterThan(0.65);
    expect(coneRatio).toBeLessThan(1);
  }
});

test('diffusion treats x, y and z independently and leaves the input untouched', () => {
  const sphere = createSphere(1, 2);
  const adjacency = buildVertexAdjacency(sphere);
  const vertexCount = sphere.positions.length / 3;
  const vectors = new Float32Array(vertexCount * 3);
  const first = new Float32Array(vertexCount);
  const second = new Float32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    vectors[v * 3] = first[v] = Math.sin(v);
    vectors[v * 3 + 1] = second[v] = Math.cos(3 * v);
  }
  const before = vectors.slice();
  const diffusedVectors = diffuseVertexValues(vectors, adjacency, 3.3);
  const diffusedFirst = diffuseScalars(first, adjacency, 3.3);
  const diffusedSecond = diffuseScalars(second, adjacency, 3.3);
  expect(Array.from(vectors)).toEqual(Array.from(before));
  for (let v = 0; v < vertexCount; v++) {
    expect(diffusedVectors[v * 3]).toBeCloseTo(diffusedFirst[v], 6);
    expect(diffusedVectors[v * 3 + 1]).toBeCloseTo(diffusedSecond[v], 6);
    expect(diffusedVectors[v * 3 + 2]).toBe(0);
  }
});

// Issue 14: a big mesh's diffusion may overwrite its input (one 12 MB array fewer on 1M vertices).
test('a diffusion allowed to overwrite its input gives the same values, for any number of steps', () => {
  const sphere = createSphere(1, 3);
  const adjacency = buildVertexAdjacency(sphere);
  const oneRing = computeOneRingNormals(sphere);
  for (const steps of [0, 0.4, 1, 2, 3.3, 8]) {
    const untouched = diffuseVertexValues(oneRing, adjacency, steps);
    const input = oneRing.slice();
    const overwritten = diffuseVertexValues(input, adjacency, steps, undefined, true);
    expect(Array.from(overwritten), `${steps} steps`).toEqual(Array.from(untouched));
  }
  expect(
    Array.from(computeSmoothedNormals(sphere, 2, { oneRingNormals: oneRing.slice(), consumeOneRingNormals: { fallbackNormals: oneRing } })),
  ).toEqual(Array.from(computeSmoothedNormals(sphere, 2)));
});

test('a sum that cancels falls back to the one-ring normal, or to the given fallback when the one-ring normals were overwritten', () => {
  // two vertices whose only neighbours point opposite ways: after one full step each sum cancels
  const mesh: IndexedMesh = { positions: new Float32Array(9), indices: new Uint32Array([0, 1, 2]) };
  const oneRing = new Float32Array([0, 0, 1, 1, 0, 0, 0, 0, -1]);
  const fallback = new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0]);
  const adjacency = buildVertexAdjacency(mesh);
  // vertex 1's neighbours 0 and 2 cancel: (0,0,1) + (0,0,-1)
  const kept = computeSmoothedNormals(mesh, Math.sqrt(0.5), { adjacency, oneRingNormals: oneRing });
  expect(Array.from(kept.subarray(3, 6))).toEqual([1, 0, 0]);
  const overwritten = computeSmoothedNormals(mesh, Math.sqrt(0.5), {
    adjacency,
    oneRingNormals: oneRing.slice(),
    consumeOneRingNormals: { fallbackNormals: fallback },
  });
  expect(Array.from(overwritten.subarray(3, 6))).toEqual([0, 1, 0]);
});
