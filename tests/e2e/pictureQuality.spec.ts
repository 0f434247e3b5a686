/**
 * Issue 11, point 2: the default enhanced Blinn-Phong shows neither 2x2 quads nor triangle
 * facets. Read back at 800x600 with the default settings and camera: quad blockiness
 * <= 1.05 and facet contrast <= 1.15 (src/report/pictureQuality.ts) on bumpy and on the
 * built-in bunny. The shape-operator estimator (the default before issue 11) fails both.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp } from './support/appPage.ts';
import { facetContrast, quadBlockiness, type ScalarImage, type TriangleImage } from '../../src/report/pictureQuality.ts';
import { OCCLUSION_JUMP_PIXELS } from '../../src/report/pictureQualitySweep.ts';

const LIMITS = { blockiness: 1.05, facetContrast: 1.15 };

/** Channels of two read-backs as base64 float arrays (JSON of 480k-pixel arrays is slow). */
async function readBack(page: Page): Promise<{ curvature: ScalarImage; triangles: TriangleImage; fov: number }> {
  const packed = await page.evaluate(async () => {
    const curvature = await window.shading.measure('curvature');
    const triangles = await window.shading.measure('triangle');
    const count = curvature.width * curvature.height;
    const channel = (data: Float32Array, c: number) => Float32Array.from({ length: count }, (_, i) => data[4 * i + c]);
    const base64 = (array: Float32Array) => {
      const bytes = new Uint8Array(array.buffer);
      let text = '';
      for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return btoa(text);
    };
    return {
      width: curvature.width,
      height: curvature.height,
      k: base64(channel(curvature.data, 0)),
      kAlpha: base64(channel(curvature.data, 3)),
      id: base64(channel(triangles.data, 0)),
      depth: base64(channel(triangles.data, 1)),
      idAlpha: base64(channel(triangles.data, 3)),
    };
  });
  const floats = (text: string) => new Float32Array(new Uint8Array(Buffer.from(text, 'base64')).buffer);
  const mask = (text: string) => Uint8Array.from(floats(text), (a) => (a === 1 ? 1 : 0));
  const { width, height } = packed;
  return {
    curvature: { width, height, values: floats(packed.k), covered: mask(packed.kAlpha) },
    triangles: { width, height, triangle: floats(packed.id), depth: floats(packed.depth), covered: mask(packed.idAlpha) },
    fov: 35,
  };
}

async function metrics(page: Page): Promise<{ blockiness: number; facetContrast: number; covered: number }> {
  const { curvature, triangles, fov } = await readBack(page);
  expect(curvature.width).toBe(800);
  const maxStep = (OCCLUSION_JUMP_PIXELS * 2 * Math.tan((fov * Math.PI) / 360)) / curvature.height;
  return {
    blockiness: quadBlockiness(curvature),
    facetContrast: facetContrast(curvature, triangles, maxStep),
    covered: curvature.covered.reduce((sum, c) => sum + c, 0),
  };
}

for (const model of ['bumpy', 'bunny'] as const) {
  test(`default enhanced Blinn-Phong on ${model}: no 2x2 quads, no triangle facets`, async ({ page }) => {
    await openApp(page, model === 'bumpy' ? '' : `model=${model}`);
    const settings = await page.evaluate(() => window.shading.get());
    expect(settings.mode).toBe('enhanced-blinn-phong');
    const measured = await metrics(page);
    console.log(
      `${model}, default (${settings.curvatureMethod}): blockiness ${measured.blockiness.toFixed(3)}, facet contrast ${measured.facetContrast.toFixed(3)}`,
    );
    expect(measured.covered).toBeGreaterThan(50_000);
    expect(measured.blockiness).toBeLessThanOrEqual(LIMITS.blockiness);
    expect(measured.facetContrast).toBeLessThanOrEqual(LIMITS.facetContrast);
  });
}

test('the metrics see the quads and facets of the shape-operator estimator on the bunny', async ({ page }) => {
  await openApp(page, 'model=bunny&curvatureMethod=shape-operator');
  const measured = await metrics(page);
  console.log(`bunny, shape-operator: blockiness ${measured.blockiness.toFixed(3)}, facet contrast ${measured.facetContrast.toFixed(3)}`);
  expect(measured.blockiness).toBeGreaterThan(LIMITS.blockiness);
  expect(measured.facetContrast).toBeGreaterThan(LIMITS.facetContrast);
});
