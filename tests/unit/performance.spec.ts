/**
 * The heavy steps on a ~1M-triangle generated mesh and on armadillo.obj: their results are
 * checked and their timings logged. Nothing here asserts a time (a loaded 2-core machine
 * failed the old bounds): speed is measured side by side in `npm run bench`.
 */

import { test, expect } from '@playwright/test';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import { computeOneRingNormals } from '../../src/geometry/vertexNormals.ts';
import { buildVertexAdjacency } from '../../src/geometry/vertexAdjacency.ts';
import { prepareMesh, smoothingWidths } from '../../src/geometry/prepareMesh.ts';
import { surfaceGaussianDegree, surfaceGaussianOperator } from '../../src/geometry/surfaceGaussian.ts';
import { modelRadius } from '../../src/geometry/meshMetrics.ts';
import { loadObj, missingModelMessage, modelPath, toTriangleSoup } from './support.ts';

/** Best of `runs` timings in ms, after one warm-up run. */
function bestTime<T>(runs: number, work: () => T): { ms: number; result: T } {
  let result = work();
  let best = Infinity;
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    result = work();
    best = Math.min(best, performance.now() - start);
  }
  return { ms: best, result };
}

test('1M-triangle soup: welding and smoothing (timings logged)', () => {
  test.setTimeout(120_000);
  const torus = createTorus(1, 0.4, 1000, 500);
  expect(torus.indices.length / 3).toBe(1_000_000);
  const soup = toTriangleSoup(torus);
  const weld = bestTime(2, () => weldVertices(soup, null));
  expect(weld.result.positions.length / 3).toBe(500_000);
  const mesh = weld.result;
  const adjacency = buildVertexAdjacency(mesh);
  const oneRingNormals = computeOneRingNormals(mesh);
  const operator = surfaceGaussianOperator(mesh.positions, adjacency);
  // the default sigma, 2.7 % of the radius (1.4)
  const widths = { sigma: 0.027 * 1.4, detailSigma: 0 };
  const sigma0 = bestTime(2, () => computeSmoothedNormals(mesh, { sigma: 0, detailSigma: 0 }, { operator, oneRingNormals }));
  const sigma2 = bestTime(2, () => computeSmoothedNormals(mesh, widths, { operator, oneRingNormals }));
  const sigma2Cold = bestTime(2, () => computeSmoothedNormals(mesh, widths));
  const prepare = bestTime(1, () => prepareMesh(soup, null, { sigma: 2, detailSigma: 0 }));
  console.log(
    `1M-triangle torus soup: weld ${weld.ms.toFixed(0)} ms; smoothing sigma 0 ${sigma0.ms.toFixed(0)} ms, ` +
      `sigma 2.7 % (${surfaceGaussianDegree(operator, widths.sigma)} products) ${sigma2.ms.toFixed(0)} ms, incl. adjacency, operator + one-ring ${sigma2Cold.ms.toFixed(0)} ms; ` +
      `prepareMesh ${prepare.ms.toFixed(0)} ms`,
  );
  expect(sigma2.result.length).toBe(mesh.positions.length);
  expect(prepare.result.triangleCount).toBe(1_000_000);
});

test('armadillo.obj: parse, weld and smoothing timings', () => {
  const path = modelPath('armadillo.obj');
  test.skip(path === null, missingModelMessage('armadillo.obj'));
  const parse = bestTime(1, () => loadObj(path!));
  const raw = parse.result;
  const weld = bestTime(2, () => weldVertices(raw.positions, raw.indices));
  const weldSoup = bestTime(2, () => weldVertices(toTriangleSoup(raw), null));
  const mesh = weld.result;
  const sigma0 = bestTime(2, () => computeSmoothedNormals(mesh, { sigma: 0, detailSigma: 0 }));
  const sigma2 = bestTime(2, () =>
    computeSmoothedNormals(mesh, smoothingWidths({ sigma: 2.7, detailSigma: 0 }, modelRadius(mesh.positions))),
  );
  const prepare = bestTime(1, () => prepareMesh(raw.positions, raw.indices, { sigma: 2, detailSigma: 0 }));
  console.log(
    `armadillo (${raw.positions.length / 3} vertices, ${raw.indices.length / 3} triangles → ` +
      `${mesh.positions.length / 3} welded): read+parse ${parse.ms.toFixed(0)} ms, weld ${weld.ms.toFixed(1)} ms, ` +
      `weld as soup ${weldSoup.ms.toFixed(1)} ms, smoothing sigma 0 ${sigma0.ms.toFixed(1)} ms, sigma 2 ${sigma2.ms.toFixed(1)} ms, ` +
      `prepareMesh ${prepare.ms.toFixed(0)} ms`,
  );
  expect(weldSoup.result.positions.length).toBe(mesh.positions.length);
  expect(sigma2.result.length).toBe(mesh.positions.length);
});
