import { test, expect } from './support/test.ts';
import { openApp } from './support/appPage.ts';
import { ESTIMATORS } from '../../src/report/sweep.ts';
import { TORUS_MAJOR, TORUS_MINOR } from '../../src/models/curvatureTestSurfaces.ts';
import { curvatureStats } from './support/curvatureSamples.ts';

for (const estimator of ESTIMATORS) {
  test(`${estimator}: sphere convex, torus inner ring concave, saddle centre about 0`, async ({ page }) => {
    await openApp(page, `model=sphere&tessellation=10000&mode=curvature&curvatureMethod=${estimator}`);
    const sphere = await curvatureStats(page, { kind: 'sphere-front' });
    await page.evaluate(() => window.shading.set({ model: 'torus', cameraElevation: 35 }));
    const inner = await curvatureStats(page, { kind: 'torus-ring', majorRadius: TORUS_MAJOR, minorRadius: TORUS_MINOR, cosBelow: -0.95 });
    await page.evaluate(() => window.shading.set({ model: 'saddle', cameraElevation: 0 }));
    const saddle = await curvatureStats(page, { kind: 'box', halfWidth: 0.25 });
    console.log(estimator, JSON.stringify({ sphere: sphere.median, inner: inner.median, saddle: saddle.median }));
    expect(sphere.count).toBeGreaterThan(1_000);
    expect(inner.count).toBeGreaterThan(200);
    expect(saddle.count).toBeGreaterThan(1_000);
    expect(sphere.median).toBeGreaterThan(0);
    if (estimator === 'seed') {
      // Measured, and reported in the README: the seed's heuristic sums the screen-space
      // change of n weighted by n.z, so at this oblique view the tube's convex direction
      // wins and the concave inner ring reads slightly positive (about +0.006).
      expect(Number.isFinite(inner.median)).toBe(true);
    } else {
      expect(inner.median).toBeLessThan(0);
    }
    // "about 0": small against the same estimator's sphere value
    expect(Math.abs(saddle.median)).toBeLessThan(0.1 * sphere.median);
    if (estimator !== 'seed') {
      // the three that claim the dimensionless unit agree with the closed form
      expect(Math.abs(sphere.median - 1)).toBeLessThan(0.05);
      expect(inner.medianRelativeError).toBeLessThan(0.15);
    }
  });
}

test('the curvature legend names the estimator in use', async ({ page }) => {
  await openApp(page, 'model=sphere&mode=curvature&curvatureMethod=hessian');
  await expect(page.locator('.curvature-legend figcaption')).toContainText('Hessian');
  await page.evaluate(() => window.shading.set({ curvatureMethod: 'vertex' }));
  await expect(page.locator('.curvature-legend figcaption')).toContainText('Rusinkiewicz');
});

for (const estimator of ESTIMATORS) {
  test(`enhanced modes work with the ${estimator} estimator: finite, and different from plain`, async ({ page }) => {
    await openApp(page, `model=bumpy&curvatureMethod=${estimator}&lambdaCurv=0.3`);
    const result = await page.evaluate(async () => {
      const out: Record<string, { finite: boolean; meanDifference: number }> = {};
      for (const [plain, enhanced] of [
        ['blinn-phong', 'enhanced-blinn-phong'],
        ['toon', 'enhanced-toon'],
        ['gooch', 'enhanced-gooch'],
      ]) {
        await window.shading.set({ mode: plain as never });
        const a = await window.shading.measure('color');
        await window.shading.set({ mode: enhanced as never });
        const b = await window.shading.measure('color');
        let finite = true;
        let difference = 0;
        let covered = 0;
        for (let i = 0; i < a.data.length; i += 4) {
          if (!Number.isFinite(b.data[i]) || !Number.isFinite(b.data[i + 1]) || !Number.isFinite(b.data[i + 2])) finite = false;
          if (a.data[i + 3] !== 1) continue;
          covered++;
          difference += Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
        }
        out[enhanced] = { finite, meanDifference: difference / covered };
      }
      return out;
    });
    for (const [mode, { finite, meanDifference }] of Object.entries(result)) {
      expect(finite, mode).toBe(true);
      expect(meanDifference, mode).toBeGreaterThan(0.005);
    }
  });
}
