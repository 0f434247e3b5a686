/**
 * The vertex estimator's K(n') with a detail floor (issue 24): without a floor the pair is
 * K(n), K(n_s) as before; with one, K(n') is the curvature of n_d + lambda (n_d - n_s), so
 * vertex noise finer than sigma_0 is kept out of the curvature while the shape's is kept.
 */
import { test, expect } from '@playwright/test';
import { detailNormalsOf, prepareMesh, type PreparedMesh } from '../../src/geometry/prepareMesh.ts';
import { computeMeanCurvatures } from '../../src/geometry/meanCurvature.ts';
import { sharpeningCurvaturePairs } from '../../src/geometry/sharpeningCurvatures.ts';
import { TEST_SURFACES } from '../../src/models/curvatureTestSurfaces.ts';
import { displaceAlongNormals } from '../../src/models/surfaceNoise.ts';
import { modelRadius } from '../../src/geometry/meshMetrics.ts';

const LAMBDA = 2; // the default lambdaSharp
const SIGMA = 2.8; // the default sigma, per cent of the radius

/** K(n') per vertex as the shader forms it, with the floor detailSigma (per cent of the radius). */
function sharpenedCurvature(prepared: PreparedMesh, detailSigma: number): Float32Array {
  const fields = [prepared.shadingNormals, prepared.smoothedNormals];
  if (detailSigma > 0) fields.push(detailNormalsOf(prepared, detailSigma));
  const [ofShading, ofField, ofDetail] = computeMeanCurvatures(prepared, fields);
  const pairs = sharpeningCurvaturePairs(ofShading, ofField, ofDetail ?? null);
  return Float32Array.from({ length: pairs.length / 2 }, (_, i) => (1 + LAMBDA) * pairs[2 * i] - LAMBDA * pairs[2 * i + 1]);
}

const rms = (a: Float32Array, b?: Float32Array) =>
  Math.sqrt(a.reduce((sum, value, i) => sum + (value - (b ? b[i] : 0)) ** 2, 0) / a.length);

test('without a floor the pair is K(n), K(n_s), unchanged', () => {
  const ofShading = Float32Array.of(1, 2, 3);
  const ofField = Float32Array.of(4, 5, 6);
  expect([...sharpeningCurvaturePairs(ofShading, ofField, null)]).toEqual([1, 4, 2, 5, 3, 6]);
  // with one: K(n_d) and K(m) - K(n) + K(n_d)
  expect([...sharpeningCurvaturePairs(ofShading, ofField, Float32Array.of(0.5, 1, 1.5))]).toEqual([0.5, 3.5, 1, 4, 1.5, 4.5]);
  expect(() => sharpeningCurvaturePairs(ofShading, Float32Array.of(1), null)).toThrow(/different meshes/);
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
