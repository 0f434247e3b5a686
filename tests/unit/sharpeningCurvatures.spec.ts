/**
 * The vertex estimator's K(n') with a detail floor (issue 24): without a floor the pair is
 * K(n), K(n_s) as before; with one, K(n') is the curvature of n_d + lambda (n_d - n_s), so
 * vertex noise finer than sigma_0 is kept out of the curvature while the shape's is kept.
 */
import { test, expect } from '@playwright/test';
import { detailNormalsOf, prepareMesh, type PreparedMesh } from '../../src/geometry/prepareMesh.ts';
import { computeMeanCurvatures } from '../../src/geometry/meanCurvature.ts';
import { combinedField, curvaturePairs, smoothedNormalsOfBand } from '../../src/geometry/sharpeningCurvatures.ts';
import { TEST_SURFACES } from '../../src/models/curvatureTestSurfaces.ts';
import { displaceAlongNormals } from '../../src/models/surfaceNoise.ts';
import { modelRadius } from '../../src/geometry/meshMetrics.ts';

const LAMBDA = 2; // the default lambdaSharp
const SIGMA = 2.8; // the default sigma, per cent of the radius

/** K(n') per vertex as the shader forms it, with the floor detailSigma (per cent of the radius). */
function sharpenedCurvature(prepared: PreparedMesh, detailSigma: number): Float32Array {
  const n = prepared.shadingNormals;
  const detail = detailSigma > 0 ? detailNormalsOf(prepared, detailSigma) : null;
  const fields = detail ? [detail, smoothedNormalsOfBand(prepared.smoothedNormals, n, detail)] : [n, prepared.smoothedNormals];
  const pairs = curvaturePairs(...(computeMeanCurvatures(prepared, fields) as [Float32Array, Float32Array]));
  return Float32Array.from({ length: pairs.length / 2 }, (_, i) => (1 + LAMBDA) * pairs[2 * i] - LAMBDA * pairs[2 * i + 1]);
}

const rms = (a: Float32Array, b?: Float32Array) =>
  Math.sqrt(a.reduce((sum, value, i) => sum + (value - (b ? b[i] : 0)) ** 2, 0) / a.length);

test('the curvature of the band combination, read term by term, equals that of the combined array', () => {
  const wave = TEST_SURFACES.wave.build(10_000);
  const prepared = prepareMesh(wave.positions, wave.indices, { sigma: SIGMA, detailSigma: 1 });
  const detail = detailNormalsOf(prepared, 1);
  const band = smoothedNormalsOfBand(prepared.smoothedNormals, prepared.shadingNormals, detail);
  const [termwise, combined] = computeMeanCurvatures(prepared, [band, combinedField(band)]);
  const scale = Math.max(...termwise.map(Math.abs));
  expect(scale).toBeGreaterThan(0);
  // equal to float32 rounding of the combined array (its terms are read in double here)
  expect(Math.max(...termwise.map((h, i) => Math.abs(h - combined[i])))).toBeLessThan(1e-5 * scale);
});

test('the pair interleaves per vertex; n_s comes back from its band form m as m - n + n_d', () => {
  expect([...curvaturePairs(Float32Array.of(1, 2, 3), Float32Array.of(4, 5, 6))]).toEqual([1, 4, 2, 5, 3, 6]);
  expect([...combinedField(smoothedNormalsOfBand(Float32Array.of(1, 0, 0), Float32Array.of(0, 1, 0), Float32Array.of(0, 0, 1)))]).toEqual([
    1, -1, 1,
  ]);
  expect(() => curvaturePairs(Float32Array.of(1), Float32Array.of(1, 2))).toThrow(/different meshes/);
  expect(() => smoothedNormalsOfBand(Float32Array.of(1), Float32Array.of(1, 2, 3), Float32Array.of(1, 2, 3))).toThrow(/different meshes/);
});

test('on a noisy wave the floor keeps vertex noise out of K(n) and keeps the shape in', () => {
  const mesh = TEST_SURFACES.wave.build(40_000);
  const amplitude = (0.1 / 100) * modelRadius(mesh.positions);
  const noisyPositions = displaceAlongNormals(mesh.positions, mesh.indices, amplitude, 1);
  const prepare = (positions: Float32Array, detailSigma: number) =>
    prepareMesh(positions.slice(), mesh.indices.slice(), { sigma: SIGMA, detailSigma });
  const noiseIn = (detailSigma: number) => {
    const clean = sharpenedCurvature(prepare(mesh.positions, detailSigma), detailSigma);
    const noisy = sharpenedCurvature(prepare(noisyPositions, detailSigma), detailSigma);
    return { clean, noise: rms(noisy, clean) };
  };
  const paper = noiseIn(0);
  const floored = noiseIn(1);
  // the noise in K(n') falls by more than 2x (measured 3.80 -> 1.38 RMS; the floor of 1 % is
  // about an edge length at 40k, so it smooths less than on a finer mesh)
  expect(floored.noise).toBeLessThan(paper.noise / 2);
  // the wave's own curvature stays: the floored clean K(n') within 15 % RMS of the paper's (measured 4 %)
  expect(rms(floored.clean, paper.clean)).toBeLessThan(0.15 * rms(paper.clean));
  for (const value of floored.clean) expect(Number.isFinite(value)).toBe(true);
});
