/**
 * Exaggerated shading's multi-scale normals: one diffusion run gives each scale what a
 * separate smoothing of that sigma gives, unit and finite, with detail shrinking per scale.
 */
import { test, expect } from '@playwright/test';
import { computeMultiScaleNormals, exaggeratedShadingSigmas } from '../../src/geometry/multiScaleNormals.ts';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import { meanEdgeLength } from '../../src/geometry/meshMetrics.ts';
import { createBumpyShape } from '../../src/models/bumpyShape.ts';
import { allUnitAndFinite, angleStatsDegrees } from './support.ts';

test('sigma_i = 2^i sigma_0', () => {
  expect(exaggeratedShadingSigmas(0.5, 4)).toEqual([0.5, 1, 2, 4]);
});

test('each scale is the smoothing of its sigma, within 0.1 degrees (Gaussians compose: the series each approximate to 1e-3)', () => {
  const mesh = createBumpyShape(4);
  // model units (radius about 1): 1 and 0.75 mean edge lengths of this level
  const edge = meanEdgeLength(mesh);
  for (const sigma0 of [edge, 0.75 * edge]) {
    const sigmas = exaggeratedShadingSigmas(sigma0, 4);
    const all = computeMultiScaleNormals(mesh, sigmas);
    const size = mesh.positions.length;
    expect(all.length).toBe(size * sigmas.length);
    expect(allUnitAndFinite(all)).toBe(true);
    const lines: string[] = [];
    const previousToNext: number[] = [];
    sigmas.forEach((sigma, i) => {
      const scale = all.subarray(i * size, (i + 1) * size);
      const stats = angleStatsDegrees(scale, computeSmoothedNormals(mesh, { sigma, detailSigma: 0 }));
      lines.push(`sigma ${sigma}: mean ${stats.mean.toExponential(2)}°, max ${stats.max.toExponential(2)}°`);
      expect(stats.max).toBeLessThan(0.1);
      if (i > 0) previousToNext.push(angleStatsDegrees(all.subarray((i - 1) * size, i * size), scale).mean);
    });
    console.log(
      `sigma_0 ${sigma0}: ${lines.join('; ')}; mean angle between neighbouring scales ${previousToNext.map((a) => a.toFixed(2)).join(', ')}°`,
    );
    // every scale removes detail the finer one had
    for (const angle of previousToNext) expect(angle).toBeGreaterThan(0.1);
  }
});

test('bad sigmas are refused with a clear message', () => {
  const mesh = createBumpyShape(2);
  expect(() => computeMultiScaleNormals(mesh, [2, 1])).toThrow(/increasing/);
  expect(() => computeMultiScaleNormals(mesh, [Number.NaN])).toThrow(/finite/);
});
