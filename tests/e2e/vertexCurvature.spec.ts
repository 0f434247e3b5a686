/**
 * The default vertex estimator on n': per-vertex tensors of n and n_s, combined per
 * fragment as (1 + lambda) K(n) - lambda K(n_s); vertex-exact, the tensor of the sharpened
 * vertex normals, is what it approximates. With a detail floor, n_d stands for n (issue 24).
 */
import { test, expect } from './support/test.ts';
import { openApp } from './support/appPage.ts';
import { curvatureStats, curvatureValues } from './support/curvatureSamples.ts';

const meanAbs = (values: number[]) =>
  values.filter(Number.isFinite).reduce((sum, v) => sum + Math.abs(v), 0) / values.filter(Number.isFinite).length;

test('enhanced curvature is (1 + lambda) K(n) - lambda K(n_s): K(n) at lambda 0, linear in lambda, and not K(n)', async ({ page }) => {
  await openApp(page, 'model=bumpy&mode=curvature&curvatureMethod=vertex&detailSigma=0');
  const ofNormal = await curvatureValues(page, {});
  const at0 = await curvatureValues(page, { mode: 'enhanced-curvature', lambdaSharp: 0 });
  const at1 = await curvatureValues(page, { lambdaSharp: 1 });
  const at2 = await curvatureValues(page, { lambdaSharp: 2 });
  const scale = meanAbs(ofNormal);
  let covered = 0;
  let worstAtZero = 0;
  let worstLinearity = 0;
  let change = 0;
  for (let i = 0; i < ofNormal.length; i++) {
    if (!Number.isFinite(ofNormal[i])) continue;
    covered++;
    worstAtZero = Math.max(worstAtZero, Math.abs(at0[i] - ofNormal[i]));
    worstLinearity = Math.max(worstLinearity, Math.abs(at2[i] - at0[i] - 2 * (at1[i] - at0[i])));
    change += Math.abs(at2[i] - at0[i]);
  }
  console.log(JSON.stringify({ covered, scale, worstAtZero, worstLinearity, meanChange: change / covered }));
  expect(covered).toBeGreaterThan(50_000);
  expect(worstAtZero).toBeLessThan(1e-5 * scale);
  expect(worstLinearity).toBeLessThan(1e-3 * scale);
  // sharpening adds the detail n - n_s carries: the curvature of n' is not that of n
  expect(change / covered).toBeGreaterThan(0.2 * scale);

  // the default floor: at lambda 0, K(n_d), with bumpy's finest detail smoothed out of it
  const floored = await curvatureValues(page, { lambdaSharp: 0, detailSigma: 1.75 });
  console.log(JSON.stringify({ flooredScale: meanAbs(floored) }));
  expect(meanAbs(floored)).toBeLessThan(0.95 * scale);
  expect(meanAbs(floored)).toBeGreaterThan(0.3 * scale);
});

test('vertex agrees with vertex-exact, the tensor of the sharpened vertex normals, on bumpy', async ({ page }) => {
  // vertex-exact sharpens n itself: no floor (docs/scale.md)
  await openApp(page, 'model=bumpy&mode=enhanced-curvature&lambdaSharp=2&detailSigma=0');
  const combined = await curvatureValues(page, { curvatureMethod: 'vertex' });
  const exact = await curvatureValues(page, { curvatureMethod: 'vertex-exact' });
  const differences = combined
    .map((v, i) => Math.abs(v - exact[i]))
    .filter(Number.isFinite)
    .sort((a, b) => a - b);
  const median = differences[Math.floor(differences.length / 2)];
  console.log(JSON.stringify({ median, scale: meanAbs(exact) }));
  expect(differences.length).toBeGreaterThan(50_000);
  expect(median).toBeLessThan(0.1 * meanAbs(exact));
});

test("on a sphere, n and n_s bend alike: the curvature of n' stays 1 for any lambda", async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-curvature&curvatureMethod=vertex&lambdaSharp=4');
  const sphere = await curvatureStats(page, { kind: 'sphere-front' });
  expect(sphere.count).toBeGreaterThan(1_000);
  expect(Math.abs(sphere.median - 1)).toBeLessThan(0.02);
});
