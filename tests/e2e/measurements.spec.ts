/**
 * The read-backs behind the picture-quality report: measure('triangle') names the
 * triangle each pixel shows, and the report-only `analytic` estimator gives each test
 * surface's closed-form curvature per pixel (refused for any other model).
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp } from './support/appPage.ts';
import { builtinModel } from '../../src/models/builtinModels.ts';
import { prepareMesh } from '../../src/geometry/prepareMesh.ts';
import { TEST_SURFACES, TEST_SURFACE_IDS } from '../../src/models/curvatureTestSurfaces.ts';

const SIZE = { width: 200, height: 150 };

/** Sampled pixels of two read-backs: every 3rd covered pixel's channels. */
async function samples(page: Page, kinds: [string, string], analytic = false): Promise<{ a: number[]; b: number[] }[]> {
  return page.evaluate(
    async ({ kinds, size, analytic }) => {
      const a = await window.shading.measure(kinds[0] as 'triangle', size.width, size.height, {
        analyticCurvature: analytic && kinds[0] === 'curvature',
      });
      const b = await window.shading.measure(kinds[1] as 'position', size.width, size.height);
      const out: { a: number[]; b: number[] }[] = [];
      for (let i = 0; i < a.data.length / 4; i += 3) {
        if (a.data[4 * i + 3] !== 1 || b.data[4 * i + 3] !== 1) continue;
        out.push({ a: [...a.data.subarray(4 * i, 4 * i + 4)], b: [...b.data.subarray(4 * i, 4 * i + 4)] });
      }
      return out;
    },
    { kinds, size: SIZE, analytic },
  );
}

test("measure('triangle'): each pixel's surface point lies in the triangle whose id it reads", async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=2500&cameraAzimuth=20&cameraElevation=15');
  const pixels = await samples(page, ['triangle', 'position']);
  const raw = await builtinModel('sphere', 2500);
  const mesh = prepareMesh(raw.positions, raw.indices, { sigma: 2, detailSigma: 0 });
  const triangleCount = mesh.indices.length / 3;
  expect(await page.evaluate(() => window.shading.modelInfo()!.triangleCount)).toBe(triangleCount);
  expect(pixels.length).toBeGreaterThan(1_000);
  let inside = 0;
  const ids = new Set<number>();
  for (const {
    a: [id],
    b: [x, y, z],
  } of pixels) {
    expect(Number.isInteger(id) && id >= 0 && id < triangleCount).toBe(true);
    ids.add(id);
    const corner = (k: number) => [0, 1, 2].map((c) => mesh.positions[3 * mesh.indices[3 * id + k] + c]);
    const [p0, p1, p2] = [corner(0), corner(1), corner(2)];
    // barycentric coordinates of the pixel's point in the triangle's plane
    const e1 = p1.map((v, c) => v - p0[c]);
    const e2 = p2.map((v, c) => v - p0[c]);
    const d = [x - p0[0], y - p0[1], z - p0[2]];
    const dot = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    const [a11, a12, a22, b1, b2] = [dot(e1, e1), dot(e1, e2), dot(e2, e2), dot(e1, d), dot(e2, d)];
    const det = a11 * a22 - a12 * a12;
    const u = (a22 * b1 - a12 * b2) / det;
    const v = (a11 * b2 - a12 * b1) / det;
    if (u >= -0.02 && v >= -0.02 && u + v <= 1.02) inside++;
  }
  // a sample point may sit on a shared edge; all but a few land in their own triangle
  expect(inside / pixels.length).toBeGreaterThan(0.995);
  // about the front half of the sphere's triangles is seen
  expect(ids.size).toBeGreaterThan(0.3 * triangleCount);
  expect(ids.size).toBeLessThan(0.6 * triangleCount);
  // the de-indexed copy and its program are freed again
  const before = await page.evaluate(() => window.shading.resources());
  await page.evaluate(() => window.shading.measure('triangle', 64, 48));
  expect(await page.evaluate(() => window.shading.resources())).toEqual(before);
});

for (const surface of TEST_SURFACE_IDS) {
  test(`analytic estimator on the ${surface}: the closed form of curvatureTestSurfaces.ts at every pixel`, async ({ page }) => {
    await openApp(page, `model=${surface}&tessellation=2500&mode=curvature&cameraAzimuth=30&cameraElevation=25`);
    const radius = await page.evaluate(() => window.shading.modelInfo()!.radius);
    const pixels = await samples(page, ['curvature', 'position'], true);
    expect(pixels.length).toBeGreaterThan(500);
    let worst = 0;
    for (const {
      a: [curvature, valid],
      b: [x, y, z],
    } of pixels) {
      expect(valid).toBe(1);
      const truth = TEST_SURFACES[surface].meanCurvature(x, y, z) * radius;
      // the capsule's curvature jumps at |y| = half length: float rounding may put a point on either side
      if (surface === 'capsule' && Math.abs(Math.abs(y) - 0.6) < 1e-4) continue;
      worst = Math.max(worst, Math.abs(curvature - truth) / (TEST_SURFACES[surface].curvatureScale * radius));
    }
    // float32 sin/cos on the GPU: the wave's is the largest, 3.5e-4 of its curvature scale
    expect(worst).toBeLessThan(1e-3);
  });
}

test('the analytic estimator is refused for a model without a closed form, with the reason', async ({ page }) => {
  await openApp(page, 'model=bumpy');
  const message = await page.evaluate(() =>
    window.shading.measure('color', 40, 30, { analyticCurvature: true }).then(
      () => 'no error',
      (error: Error) => error.message,
    ),
  );
  expect(message).toContain('the analytic estimator exists only for the test surfaces');
  expect(message).toContain('"bumpy"');
  // the curvature methods offered to users do not include it
  expect(await page.locator('.lil-gui option[value="analytic"]').count()).toBe(0);
});
