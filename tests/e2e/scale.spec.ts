/**
 * Issue 24, point 4: the enhancement follows the shape, not the triangulation. Measured with
 * the report's own code (report.html's strength(): src/report/scaleSweep.ts) at 400x300,
 * default settings and camera: E = mean |L_enhanced - L_plain| of Rec. 709 luminance.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import type { MeshFacts } from '../../src/report/scaleSweep.ts';
import { E_BAND, MIN_SIGMA_EDGE_LENGTHS } from '../../src/report/scaleDocument.ts';
import type { Settings } from '../../src/settings/Settings.ts';

/**
 * A measured reference, not a result: E of bumpy with the default settings on main at 1cbd364
 * (sigma 2 mean edge lengths, before issue 24), by `node scripts/report.mjs --sweep full
 * --scale-only` on SwiftShader, 2026-12-22 (/work/baseline-E.json): 0.06513.
 */
const BUMPY_BASELINE_E = 0.06513;

async function strength(page: Page, patch: Partial<Settings>): Promise<{ e: number; mesh: MeshFacts }> {
  return page.evaluate(([p]) => window.curvatureReport.strength(p, 400, 300), [patch] as const);
}

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await page.goto('report.html');
  await page.waitForFunction(() => window.curvatureReport !== undefined);
});

test('the default look of bumpy is within 15 % of its E before issue 24', async ({ page }) => {
  const { e } = await strength(page, { model: 'bumpy' });
  expect(e / BUMPY_BASELINE_E, `E ${e.toFixed(5)} against ${BUMPY_BASELINE_E}`).toBeGreaterThanOrEqual(0.85);
  expect(e / BUMPY_BASELINE_E, `E ${e.toFixed(5)} against ${BUMPY_BASELINE_E}`).toBeLessThanOrEqual(1.15);
});

test('the wave at 40k and at 160k triangles is enhanced alike: E within 0.8-1.25x', async ({ page }) => {
  test.setTimeout(180_000);
  const coarse = await strength(page, { model: 'wave', tessellation: 40_000 });
  const fine = await strength(page, { model: 'wave', tessellation: 160_000 });
  // the band holds where the default sigma spans 1.5 edge lengths; both meshes must
  expect(coarse.mesh.sigmaEdgeLengths, 'the default sigma in mean edge lengths of the 40k wave').toBeGreaterThanOrEqual(
    MIN_SIGMA_EDGE_LENGTHS,
  );
  const ratio = coarse.e / fine.e;
  const message = `E ${coarse.e.toFixed(5)} at ${coarse.mesh.triangles} triangles, ${fine.e.toFixed(5)} at ${fine.mesh.triangles}: ${ratio.toFixed(2)}x (2.0x with sigma in edge lengths)`;
  expect(ratio, message).toBeGreaterThanOrEqual(E_BAND[0]);
  expect(ratio, message).toBeLessThanOrEqual(E_BAND[1]);
});
