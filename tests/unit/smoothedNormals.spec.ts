/**
 * Smoothed normals n_s (the surface Gaussian of surfaceGaussian.ts, sigma in model units):
 * sigma = 0 matches the seed, smooth surfaces are preserved, detail grows with sigma, the
 * filter is the Gaussian exp(-sigma² k² / 2) whatever the resolution, thin parts do not leak,
 * and the detail floor takes the band n_sigma0 - n_s.
 */

import { test, expect } from '@playwright/test';
import { computeSmoothedNormals, type SmoothingWidths } from '../../src/geometry/smoothedNormals.ts';
import { applySurfaceGaussian, surfaceGaussianDegree, surfaceGaussianOperator } from '../../src/geometry/surfaceGaussian.ts';
import { heatKernelCoefficients, HEAT_KERNEL_TOLERANCE } from '../../src/geometry/chebyshevHeatKernel.ts';
import { computeOneRingNormals, computeShadingNormals } from '../../src/geometry/vertexNormals.ts';
import { buildVertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { createBumpyShape } from '../../src/models/bumpyShape.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { meanEdgeLength, modelRadius } from '../../src/geometry/meshMetrics.ts';
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';
import { allUnitAndFinite, angleStatsDegrees, loadObj, meanDifferenceLength, missingModelMessage, modelPath } from './support.ts';

const widths = (sigma: number, detailSigma = 0): SmoothingWidths => ({ sigma, detailSigma });

test('sigma = 0 returns the one-ring normals exactly', () => {
  const mesh = createBumpyShape(4);
  const oneRing = computeOneRingNormals(mesh);
  const smoothed = computeSmoothedNormals(mesh, widths(0));
  expect(smoothed).not.toBe(oneRing);
  expect(Array.from(smoothed)).toEqual(Array.from(oneRing));
});

test('the heat kernel series: within its tolerance of exp(-t lambda) on the whole spectrum, degree about sqrt(beta)', () => {
  for (const beta of [0.01, 1, 10, 100, 1000]) {
    const c = heatKernelCoefficients(beta);
    let worst = 0;
    for (let s = 0; s <= 200; s++) {
      const x = -1 + s / 100; // lambda = Lambda (1 + x) / 2, so exp(-t lambda) = exp(-beta (1 + x))
      let value = c[0] / 2;
      for (let k = 1; k < c.length; k++) value += c[k] * Math.cos(k * Math.acos(x));
      worst = Math.max(worst, Math.abs(value - Math.exp(-beta * (1 + x))));
    }
    console.log(`beta ${beta}: degree ${c.length - 1}, largest error ${worst.toExponential(2)}`);
    expect(worst, `beta ${beta}`).toBeLessThanOrEqual(HEAT_KERNEL_TOLERANCE);
    expect(c.length - 1).toBeLessThan(5 * Math.sqrt(beta) + 6);
  }
  expect(Array.from(heatKernelCoefficients(0))).toEqual([2]);
});

test('smoothed normals of a fine sphere stay close to the analytic normals', () => {
  const sphere = createSphere(1, 5);
  const edge = meanEdgeLength(sphere);
  for (const sigma of [2 * edge, 4 * edge]) {
    const stats = angleStatsDegrees(computeSmoothedNormals(sphere, widths(sigma)), sphere.normals);
    console.log(`sphere level 5, sigma ${sigma.toFixed(3)}: mean ${stats.mean.toFixed(4)}°, max ${stats.max.toFixed(4)}°`);
    expect(stats.mean).toBeLessThan(1);
    expect(stats.max).toBeLessThan(3);
  }
});

test('smoothing actually smooths: the error a noisy sphere adds over the clean sphere shrinks with sigma', () => {
  const sphere = createSphere(1, 5);
  const edge = meanEdgeLength(sphere);
  const noisy = sphere.positions.slice();
  // Deterministic radial noise of ±10 % of the edge length (edge ≈ 0.038 at level 5).
  for (let o = 0; o < noisy.length; o += 3) {
    const scale = 1 + 0.004 * Math.sin(o * 12.9898);
    noisy[o] *= scale;
    noisy[o + 1] *= scale;
    noisy[o + 2] *= scale;
  }
  const noisyMesh = { positions: noisy, indices: sphere.indices };
  const meanError = (mesh: IndexedMesh, sigma: number) =>
    angleStatsDegrees(computeSmoothedNormals(mesh, widths(sigma)), sphere.normals).mean;
  const sigmas = [0, 1, 2, 4].map((s) => s * edge);
  const noiseErrors = sigmas.map((sigma) => meanError(noisyMesh, sigma) - meanError(sphere, sigma));
  console.log(`noisy sphere, mean angle added by the noise for sigma 0/1/2/4 edges: ${noiseErrors.map((e) => e.toFixed(3)).join(', ')}°`);
  expect(noiseErrors[0]).toBeGreaterThan(1);
  for (let i = 1; i < noiseErrors.length; i++) expect(noiseErrors[i]).toBeLessThan(noiseErrors[i - 1]);
  expect(noiseErrors[noiseErrors.length - 1]).toBeLessThan(0.1);
});

test('results are unit length and finite, also for isolated vertices and degenerate fans; bad widths are refused', () => {
  const mesh = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 2, 0, 0, 3, 0, 0, 4, 0, 0]),
    indices: new Uint32Array([0, 1, 2, 4, 5, 6]),
  };
  for (const sigma of [0, 0.5, 2]) expect(allUnitAndFinite(computeSmoothedNormals(mesh, widths(sigma, sigma / 4)))).toBe(true);
  // Two opposite coincident triangles: the smoothed sums cancel; falls back to one-ring normal.
  const sheet = {
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
    indices: new Uint32Array([0, 1, 2, 0, 2, 1]),
  };
  expect(allUnitAndFinite(computeSmoothedNormals(sheet, widths(2, 0.5)))).toBe(true);
  expect(() => computeSmoothedNormals(sheet, widths(-1))).toThrow(/sigma must be a finite number >= 0/);
  expect(() => computeSmoothedNormals(sheet, widths(NaN))).toThrow(RangeError);
  expect(() => computeSmoothedNormals(sheet, widths(1, Infinity))).toThrow(/detailSigma/);
});

test('progress rises to 1, once per product of the series (and once for sigma 0)', () => {
  const mesh = createSphere(1, 2);
  const operator = surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
  for (const sigma of [0.3, 0.1, 0]) {
    const fractions: number[] = [];
    computeSmoothedNormals(mesh, widths(sigma), { operator, onProgress: (fraction) => fractions.push(fraction) });
    expect(fractions.length, `sigma ${sigma}`).toBe(sigma === 0 ? 1 : surfaceGaussianDegree(operator, sigma));
    expect(fractions[fractions.length - 1]).toBe(1);
    for (let i = 1; i < fractions.length; i++) expect(fractions[i]).toBeGreaterThan(fractions[i - 1]);
  }
});

test('reusing a given operator and one-ring normals gives the same result', () => {
  const mesh = createBumpyShape(3);
  const direct = computeSmoothedNormals(mesh, widths(0.05, 0.01));
  const reused = computeSmoothedNormals(mesh, widths(0.05, 0.01), {
    operator: surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh)),
    oneRingNormals: computeOneRingNormals(mesh),
    shadingNormals: computeShadingNormals(mesh),
  });
  expect(Array.from(reused)).toEqual(Array.from(direct));
});

/** Measures mean |n − n_s| for each sigma (per cent of the radius) and checks that it grows and is clearly non-zero. */
function checkDetailGrowsWithSigma(name: string, mesh: IndexedMesh): void {
  const shadingNormals = computeShadingNormals(mesh);
  const operator = surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
  const oneRingNormals = computeOneRingNormals(mesh);
  const radius = modelRadius(mesh.positions);
  const percents = [0, 1, 2.7, 5];
  const means = percents.map((percent) =>
    meanDifferenceLength(shadingNormals, computeSmoothedNormals(mesh, widths((percent / 100) * radius), { operator, oneRingNormals })),
  );
  console.log(`${name}: mean |n - n_s| for sigma ${percents.join('/')} % of the radius: ${means.map((m) => m.toFixed(4)).join(', ')}`);
  for (let i = 1; i < means.length; i++) expect(means[i], `sigma ${percents[i]} %`).toBeGreaterThan(means[i - 1]);
  expect(means[2]).toBeGreaterThan(0.05);
}

test('on the bumpy default shape, mean |n - n_s| grows with sigma and is clearly above zero at the default', () => {
  checkDetailGrowsWithSigma('bumpy shape (level 6)', createBumpyShape());
});

test('on armadillo.obj, mean |n - n_s| grows with sigma and is clearly above zero at the default', () => {
  const path = modelPath('armadillo.obj');
  test.skip(path === null, missingModelMessage('armadillo.obj'));
  const raw = loadObj(path!);
  checkDetailGrowsWithSigma('armadillo', weldVertices(raw.positions, raw.indices));
});

/** A flat square of side 1 in z = 0, as a grid of n x n squares with alternating diagonals. */
function createPlane(n: number): IndexedMesh {
  const positions = new Float32Array((n + 1) * (n + 1) * 3);
  for (let j = 0; j <= n; j++)
    for (let i = 0; i <= n; i++) {
      const o = 3 * (j * (n + 1) + i);
      positions[o] = i / n;
      positions[o + 1] = j / n;
    }
  const indices: number[] = [];
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i,
        b = a + 1,
        c = a + n + 1,
        d = c + 1;
      if ((i + j) % 2 === 0) indices.push(a, b, d, a, d, c);
      else indices.push(a, b, c, b, d, c);
    }
  return { positions, indices: new Uint32Array(indices) };
}

test('a sinusoidal normal field is attenuated by exp(-sigma² k² / 2): three wavenumbers, two resolutions 16x apart, within 5 %', () => {
  const sigma = 0.04; // model units, on a plane of side 1
  const margin = 5 * sigma; // away from the border, where the Gaussian is cut off
  const lines: string[] = [];
  for (const n of [64, 256]) {
    const plane = createPlane(n);
    const operator = surfaceGaussianOperator(plane.positions, buildVertexAdjacency(plane));
    const vertexCount = plane.positions.length / 3;
    for (const sigmaK of [0.5, 1, 1.5]) {
      const k = sigmaK / sigma;
      // the tilt of n = normalize(sin(k x), 0, 1) is linear in the field: x-component sin(k x), along a diagonal too
      for (const [dx, dy] of [
        [1, 0],
        [Math.SQRT1_2, Math.SQRT1_2],
      ]) {
        const field = new Float32Array(vertexCount * 3);
        const phase = (v: number) => k * (dx * plane.positions[3 * v] + dy * plane.positions[3 * v + 1]);
        for (let v = 0; v < vertexCount; v++) {
          field[3 * v] = Math.sin(phase(v));
          field[3 * v + 2] = 1;
        }
        const smoothed = applySurfaceGaussian(field, operator, sigma);
        let projection = 0,
          norm = 0,
          constantError = 0;
        for (let v = 0; v < vertexCount; v++) {
          const x = plane.positions[3 * v],
            y = plane.positions[3 * v + 1];
          if (x < margin || x > 1 - margin || y < margin || y > 1 - margin) continue;
          projection += smoothed[3 * v] * Math.sin(phase(v));
          norm += Math.sin(phase(v)) ** 2;
          constantError = Math.max(constantError, Math.abs(smoothed[3 * v + 2] - 1));
        }
        expect(constantError).toBeLessThan(2e-3); // the constant passes
        const measured = projection / norm;
        const expected = Math.exp(-(sigmaK * sigmaK) / 2);
        lines.push(
          `${2 * n * n} triangles, sigma k ${sigmaK}, ${dy === 0 ? 'along x' : 'diagonal'}: ${measured.toFixed(4)} vs ${expected.toFixed(4)}`,
        );
        expect(Math.abs(measured / expected - 1), lines[lines.length - 1]).toBeLessThan(0.05);
      }
    }
  }
  console.log(lines.join('\n'));
});

/** A closed box of side 1 x 1 x thickness, each face an n x n grid, welded. */
function createThinBox(n: number, thickness: number): IndexedMesh {
  const positions: number[] = [];
  const indices: number[] = [];
  const size = [1, 1, thickness];
  // each face: a fixed axis at 0 or its size, two running axes, oriented outwards
  for (let axis = 0; axis < 3; axis++)
    for (const side of [0, 1]) {
      const [u, w] = [(axis + 1) % 3, (axis + 2) % 3];
      const first = positions.length / 3;
      for (let j = 0; j <= n; j++)
        for (let i = 0; i <= n; i++) {
          const point = [0, 0, 0];
          point[axis] = side * size[axis];
          point[u] = (i / n) * size[u];
          point[w] = (j / n) * size[w];
          positions.push(...point);
        }
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++) {
          const a = first + j * (n + 1) + i,
            b = a + 1,
            c = a + n + 1,
            d = c + 1;
          if (side === 1) indices.push(a, b, d, a, d, c);
          else indices.push(a, d, b, a, c, d);
        }
    }
  return weldVertices(new Float32Array(positions), new Uint32Array(indices));
}

test('thin parts do not leak into each other: the two faces of a thin slab, far apart on the surface, keep their normals', () => {
  const thickness = 0.01;
  const box = createThinBox(40, thickness);
  const sigma = 0.05; // 5x the thickness: a Gaussian in space would average the two faces to nothing
  const smoothed = computeSmoothedNormals(box, widths(sigma));
  let worst = 0,
    checked = 0;
  for (let v = 0; v < smoothed.length / 3; v++) {
    const [x, y, z] = [box.positions[3 * v], box.positions[3 * v + 1], box.positions[3 * v + 2]];
    if (Math.min(x, 1 - x, y, 1 - y) < 4 * sigma) continue; // 4 sigma from the rim, along the surface
    const outward = z > thickness / 2 ? 1 : -1;
    worst = Math.max(worst, (Math.acos(Math.min(1, outward * smoothed[3 * v + 2])) * 180) / Math.PI);
    checked++;
  }
  console.log(
    `thin slab (thickness ${thickness}, sigma ${sigma}): ${checked} vertices of both faces, largest angle to the face normal ${worst.toFixed(3)}°`,
  );
  expect(checked).toBeGreaterThan(1000);
  expect(worst).toBeLessThan(1);
});

test('the detail floor: the mask n - (handed-on n_s) is the band n_sigma0 - n_s; sigma_0 = 0 is n_s exactly', () => {
  const mesh = createBumpyShape(5);
  const radius = modelRadius(mesh.positions);
  const sigma = 0.03 * radius,
    detailSigma = 0.008 * radius;
  const n = computeShadingNormals(mesh);
  const plain = computeSmoothedNormals(mesh, widths(sigma));
  expect(Array.from(computeSmoothedNormals(mesh, widths(sigma, 0)))).toEqual(Array.from(plain));
  const banded = computeSmoothedNormals(mesh, widths(sigma, detailSigma));
  expect(allUnitAndFinite(banded)).toBe(true);
  // n_sigma0: the shading normals smoothed at sigma_0, as the floor smooths them
  const operator = surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
  const nDetail = applySurfaceGaussian(n, operator, detailSigma);
  let worst = 0,
    bandSize = 0,
    fullSize = 0;
  for (let v = 0; v < n.length; v += 3) {
    const length = Math.hypot(nDetail[v], nDetail[v + 1], nDetail[v + 2]);
    for (let c = 0; c < 3; c++) {
      const band = nDetail[v + c] / length - plain[v + c];
      worst = Math.max(worst, Math.abs(n[v + c] - banded[v + c] - band));
      bandSize += Math.abs(band);
      fullSize += Math.abs(n[v + c] - plain[v + c]);
    }
  }
  console.log(
    `bumpy level 5: |mask - band| at most ${worst.toFixed(4)}; mean |band| ${(bandSize / n.length).toFixed(4)} vs |n - n_s| ${(fullSize / n.length).toFixed(4)}`,
  );
  // equal up to the normalisation of n - n_sigma0 + n_s, which is second order in the band
  expect(worst).toBeLessThan(0.03);
  expect(bandSize).toBeLessThan(fullSize);
});

// Issue 14: a big mesh's smoothing may overwrite its input (one 12 MB array fewer on 1M vertices).
test('a smoothing allowed to overwrite its input gives the same values', () => {
  const sphere = createSphere(1, 3);
  const operator = surfaceGaussianOperator(sphere.positions, buildVertexAdjacency(sphere));
  const oneRing = computeOneRingNormals(sphere);
  for (const sigma of [0, 0.01, 0.1, 0.4]) {
    const untouched = applySurfaceGaussian(oneRing, operator, sigma);
    const overwritten = applySurfaceGaussian(oneRing.slice(), operator, sigma, undefined, true);
    expect(Array.from(overwritten), `sigma ${sigma}`).toEqual(Array.from(untouched));
  }
  expect(
    Array.from(
      computeSmoothedNormals(sphere, widths(0.2), { oneRingNormals: oneRing.slice(), consumeOneRingNormals: { fallbackNormals: oneRing } }),
    ),
  ).toEqual(Array.from(computeSmoothedNormals(sphere, widths(0.2))));
});

test('a sum that cancels falls back to the one-ring normal, or to the given fallback when the one-ring normals were overwritten', () => {
  // vertex 1 sits halfway between two opposite normals and has none of its own: by symmetry its
  // smoothed sum is exactly zero at every sigma
  const mesh: IndexedMesh = { positions: new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0]), indices: new Uint32Array([0, 1, 2]) };
  const oneRing = new Float32Array([0, 0, 1, 0, 0, 0, 0, 0, -1]);
  const fallback = new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0]);
  const operator = surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
  const kept = computeSmoothedNormals(mesh, widths(0.7), { operator, oneRingNormals: oneRing });
  expect(Array.from(kept.subarray(3, 6))).toEqual([0, 0, 0]); // its one-ring normal, whatever that is
  expect(Math.abs(kept[2])).toBeCloseTo(1, 6); // the others are unit
  const overwritten = computeSmoothedNormals(mesh, widths(0.7), {
    operator,
    oneRingNormals: oneRing.slice(),
    consumeOneRingNormals: { fallbackNormals: fallback },
  });
  expect(Array.from(overwritten.subarray(3, 6))).toEqual([0, 1, 0]);
});
