import { test, expect } from './support/test.ts';
import { openApp } from './support/appPage.ts';
import { curvatureStats } from './support/curvatureSamples.ts';
import { TORUS_MAJOR as TORUS_MAJOR_RADIUS, TORUS_MINOR as TORUS_MINOR_RADIUS } from '../../src/models/curvatureTestSurfaces.ts';

// The unit sphere's mean curvature times its radius is exactly 1.
test('curvature on a sphere is positive, uniform and 1 away from the silhouette', async ({ page }) => {
  await openApp(page, 'model=sphere&mode=curvature');
  const stats = await curvatureStats(page, { kind: 'sphere-front' });
  console.log('sphere curvature', JSON.stringify(stats));
  expect(stats.count).toBeGreaterThan(5_000);
  expect(stats.p05).toBeGreaterThan(0);
  expect(Math.abs(stats.median - 1)).toBeLessThan(0.03);
  expect(stats.medianRelativeError).toBeLessThan(0.03);
  expect(stats.p95 - stats.p05).toBeLessThan(0.15);
});

test('sphere curvature does not change when zoomed 2x or when the model is scaled 1000x', async ({ page }) => {
  await openApp(page, 'model=sphere&mode=curvature');
  const base = await curvatureStats(page, { kind: 'sphere-front' });
  await page.evaluate(() => window.shading.set({ cameraDistance: window.shading.get().cameraDistance / 2 }));
  const zoomed = await curvatureStats(page, { kind: 'sphere-front' });
  await page.evaluate(() => window.shading.set({ cameraDistance: window.shading.get().cameraDistance * 2, modelScale: 1000 }));
  const scaled = await curvatureStats(page, { kind: 'sphere-front' });
  await page.evaluate(() => window.shading.set({ modelScale: 0.001 }));
  const shrunk = await curvatureStats(page, { kind: 'sphere-front' });
  console.log('invariance', JSON.stringify({ base, zoomed, scaled, shrunk }));
  for (const other of [zoomed, scaled, shrunk]) {
    expect(other.count).toBeGreaterThan(1_000);
    expect(Math.abs(other.median / base.median - 1)).toBeLessThan(0.03);
  }
});

test('curvature on a torus: the outer ring is convex and the inner ring concave', async ({ page }) => {
  // Seen from 35 degrees above the ring plane, so the inner wall shows through the hole.
  await openApp(page, 'model=torus&mode=curvature&cameraElevation=35');
  const torus = { kind: 'torus-ring' as const, majorRadius: TORUS_MAJOR_RADIUS, minorRadius: TORUS_MINOR_RADIUS };
  const outer = await curvatureStats(page, { ...torus, cosAbove: 0.9 });
  const inner = await curvatureStats(page, { ...torus, cosBelow: -0.95 });
  console.log('torus', JSON.stringify({ outer, inner }));
  expect(outer.count).toBeGreaterThan(500);
  expect(inner.count).toBeGreaterThan(200);
  expect(outer.p05).toBeGreaterThan(0);
  expect(inner.p95).toBeLessThan(0);
  // and close to the closed form H = (R + 2r cos v) / (2r (R + r cos v))
  expect(outer.medianRelativeError).toBeLessThan(0.05);
  expect(inner.medianRelativeError).toBeLessThan(0.1);
});
