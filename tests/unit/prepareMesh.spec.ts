/** The whole pipeline: welding, normals, metrics, errors, progress and sigma recomputation. */

import { test, expect } from '@playwright/test';
import {
  holdsMeshArrays,
  holdsSmoothingInputs,
  prepareMesh,
  recomputeSmoothedNormals,
  restoreMeshArrays,
  smoothingWidths,
} from '../../src/geometry/prepareMesh.ts';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import { computeShadingNormals } from '../../src/geometry/vertexNormals.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { allUnitAndFinite, angleStatsDegrees, toTriangleSoup } from './support.ts';

test('a sphere soup is welded, measured and given both normal fields; positions are not recentred', () => {
  const sphere = createSphere(2, 4);
  const soup = toTriangleSoup(sphere);
  for (let o = 0; o < soup.length; o += 3) soup[o] += 5;
  const prepared = prepareMesh(soup, null, { sigma: 2, detailSigma: 0 });
  expect(prepared.vertexCount).toBe(sphere.positions.length / 3);
  expect(prepared.triangleCount).toBe(sphere.indices.length / 3);
  expect(prepared.positions.length).toBe(prepared.vertexCount * 3);
  expect(prepared.shadingNormals.length).toBe(prepared.vertexCount * 3);
  expect(prepared.smoothedNormals.length).toBe(prepared.vertexCount * 3);
  expect(prepared.center[0]).toBeCloseTo(5, 5);
  expect(prepared.center[1]).toBeCloseTo(0, 5);
  expect(prepared.radius).toBeCloseTo(2, 4);
  expect(prepared.meanEdgeLength).toBeGreaterThan(0.05);
  expect(prepared.meanEdgeLength).toBeLessThan(0.2);
  expect(Math.max(...prepared.positions.filter((_, i) => i % 3 === 0))).toBeCloseTo(7, 4);
  expect(allUnitAndFinite(prepared.shadingNormals)).toBe(true);
  expect(allUnitAndFinite(prepared.smoothedNormals)).toBe(true);

  // Analytic normals of the welded (shifted) sphere: position minus centre, over radius.
  const analytic = new Float32Array(prepared.positions.length);
  for (let o = 0; o < analytic.length; o += 3) {
    analytic[o] = (prepared.positions[o] - 5) / 2;
    analytic[o + 1] = prepared.positions[o + 1] / 2;
    analytic[o + 2] = prepared.positions[o + 2] / 2;
  }
  expect(angleStatsDegrees(prepared.shadingNormals, analytic).max).toBeLessThan(2);
  expect(Array.from(prepared.shadingNormals)).toEqual(Array.from(computeShadingNormals(prepared)));
  expect(Array.from(prepared.smoothedNormals)).toEqual(
    Array.from(computeSmoothedNormals(prepared, smoothingWidths({ sigma: 2, detailSigma: 0 }, prepared.radius))),
  );
});

test('recomputeSmoothedNormals matches a fresh computation, also on a structured-cloned mesh', () => {
  const sphere = createSphere(1, 3);
  const prepared = prepareMesh(sphere.positions, sphere.indices, { sigma: 1, detailSigma: 0 });
  for (const sigma of [0, 0.7, 3]) {
    const expected = Array.from(computeSmoothedNormals(prepared, smoothingWidths({ sigma, detailSigma: 0 }, prepared.radius)));
    expect(Array.from(recomputeSmoothedNormals(prepared, { sigma: sigma, detailSigma: 0 })), `sigma ${sigma}`).toEqual(expected);
    // What the app gets back from a Worker: a copy without the cached adjacency.
    expect(
      Array.from(recomputeSmoothedNormals(structuredClone(prepared), { sigma: sigma, detailSigma: 0 })),
      `clone, sigma ${sigma}`,
    ).toEqual(expected);
  }
  // A different sigma gives a different field (the cache does not return stale results).
  expect(Array.from(recomputeSmoothedNormals(prepared, { sigma: 3, detailSigma: 0 }))).not.toEqual(Array.from(prepared.smoothedNormals));
});

test('progress goes from 0 to 1 without going back, naming the stages', () => {
  const sphere = createSphere(1, 3);
  const reports: Array<[number, string]> = [];
  prepareMesh(sphere.positions, sphere.indices, { sigma: 2, detailSigma: 0 }, (fraction, stage) => reports.push([fraction, stage]));
  expect(reports[0][0]).toBe(0);
  expect(reports[reports.length - 1][0]).toBe(1);
  for (let i = 1; i < reports.length; i++) expect(reports[i][0]).toBeGreaterThanOrEqual(reports[i - 1][0]);
  const stages = new Set(reports.map(([, stage]) => stage));
  expect(stages.has('welding')).toBe(true);
  expect(stages.has('smoothed normals')).toBe(true);
});

test('empty input and meshes with nothing left after welding throw clear errors', () => {
  expect(() => prepareMesh(new Float32Array(0), null, { sigma: 2, detailSigma: 0 })).toThrow(/no vertices/);
  expect(() => prepareMesh(new Float32Array(9), new Uint32Array(0), { sigma: 2, detailSigma: 0 })).toThrow(/no triangles/);
  expect(() => prepareMesh(new Float32Array(6), null, { sigma: 2, detailSigma: 0 })).toThrow(/no triangles/);
  // A triangle whose corners all coincide: degenerate after welding.
  expect(() => prepareMesh(new Float32Array([1, 1, 1, 1, 1, 1, 1, 1, 1]), null, { sigma: 2, detailSigma: 0 })).toThrow(/after welding/);
});

test('a mesh whose arrays were given away still re-smooths from its cache, and takes copies back', () => {
  const sphere = createSphere(1, 3);
  const prepared = prepareMesh(sphere.positions, sphere.indices, { sigma: 2, detailSigma: 0 });
  const kept = {
    positions: prepared.positions.slice(),
    indices: prepared.indices.slice(),
    shadingNormals: prepared.shadingNormals.slice(),
  };
  const before = recomputeSmoothedNormals(prepared, { sigma: 1.5, detailSigma: 0 });
  // what the Worker does when it posts them to the app
  structuredClone([prepared.positions, prepared.indices, prepared.shadingNormals], {
    transfer: [prepared.positions.buffer, prepared.indices.buffer, prepared.shadingNormals.buffer],
  });
  expect(holdsMeshArrays(prepared)).toBe(false);
  expect(Array.from(recomputeSmoothedNormals(prepared, { sigma: 1.5, detailSigma: 0 }))).toEqual(Array.from(before));
  expect(() => restoreMeshArrays(prepared, { ...kept, indices: kept.indices.subarray(3) })).toThrow(/another mesh/);
  restoreMeshArrays(prepared, kept);
  expect(holdsMeshArrays(prepared)).toBe(true);
  expect(prepared.positions).toBe(kept.positions);
  expect(Array.from(recomputeSmoothedNormals(prepared, { sigma: 1.5, detailSigma: 0 }))).toEqual(Array.from(before));
});

// Issue 14: a big mesh keeps no adjacency and one-ring normals (its diffusion overwrites the
// one-ring normals); the smoothing is the same, and a later sigma rebuilds what it reads.
test('a big mesh keeps no smoothing inputs, smooths the same, and a new sigma rebuilds them from its arrays', () => {
  const sphere = createSphere(1, 4);
  const triangles = sphere.indices.length / 3;
  const kept = prepareMesh(sphere.positions.slice(), sphere.indices.slice(), { sigma: 2, detailSigma: 0 });
  const big = prepareMesh(
    sphere.positions.slice(),
    sphere.indices.slice(),
    { sigma: 2, detailSigma: 0 },
    undefined,
    undefined,
    undefined,
    false,
    triangles,
  );
  expect(holdsSmoothingInputs(kept)).toBe(true);
  expect(holdsSmoothingInputs(big)).toBe(false);
  expect(Array.from(big.smoothedNormals)).toEqual(Array.from(kept.smoothedNormals));
  expect(Array.from(big.shadingNormals)).toEqual(Array.from(kept.shadingNormals));
  // one more triangle than the mesh has: kept
  const under = prepareMesh(
    sphere.positions.slice(),
    sphere.indices.slice(),
    { sigma: 2, detailSigma: 0 },
    undefined,
    undefined,
    undefined,
    false,
    triangles + 1,
  );
  expect(holdsSmoothingInputs(under)).toBe(true);
  // a big mesh's next sigma needs its arrays: without them there is nothing to rebuild from
  const arrays = { positions: big.positions.slice(), indices: big.indices.slice(), shadingNormals: big.shadingNormals.slice() };
  structuredClone([big.positions, big.indices, big.shadingNormals], {
    transfer: [big.positions.buffer, big.indices.buffer, big.shadingNormals.buffer],
  });
  restoreMeshArrays(big, arrays);
  expect(Array.from(recomputeSmoothedNormals(big, { sigma: 3, detailSigma: 0 }))).toEqual(
    Array.from(recomputeSmoothedNormals(kept, { sigma: 3, detailSigma: 0 })),
  );
  expect(holdsSmoothingInputs(big)).toBe(true);
});

// The Worker transfers a smaller mesh's arrays to the app in onUnsmoothed, before the smoothing runs.
test('a mesh whose arrays are taken before its smoothing smooths as one whose arrays stay', () => {
  const sphere = createSphere(1, 4);
  const stays = prepareMesh(sphere.positions.slice(), sphere.indices.slice(), { sigma: 2, detailSigma: 0 });
  let taken = 0;
  const given = prepareMesh(
    sphere.positions.slice(),
    sphere.indices.slice(),
    { sigma: 2, detailSigma: 0 },
    undefined,
    undefined,
    (unsmoothed) => {
      structuredClone([unsmoothed.positions, unsmoothed.indices, unsmoothed.shadingNormals], {
        transfer: [unsmoothed.positions.buffer, unsmoothed.indices.buffer, unsmoothed.shadingNormals.buffer],
      });
      taken = unsmoothed.indices.length === 0 ? 1 : 0;
    },
  );
  expect(taken).toBe(1);
  expect(holdsMeshArrays(given)).toBe(false);
  expect(Array.from(given.smoothedNormals)).toEqual(Array.from(stays.smoothedNormals));
  // and a later sigma still smooths from what it kept
  expect(holdsSmoothingInputs(given)).toBe(true);
  expect(Array.from(recomputeSmoothedNormals(given, { sigma: 3, detailSigma: 0 }))).toEqual(
    Array.from(recomputeSmoothedNormals(stays, { sigma: 3, detailSigma: 0 })),
  );
});
