/**
 * Exaggerated shading (Rusinkiewicz, Burns & DeCarlo 2006), the third peer method of issue 13:
 * pixel facts read back as floats, its per-scale attributes only while shown, the clamp of
 * the number of scales, and its probe values.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, canvasHalves, largestDifference } from './support/appPage.ts';
import type { Settings } from '../../src/settings/Settings.ts';
import { MAX_EXAGGERATED_SCALES } from '../../src/settings/modes.ts';

/** The unclamped colour (RGBA32F) of `patch`'s state. */
async function colours(page: Page, patch: Partial<Settings>): Promise<number[]> {
  return page.evaluate(async (p) => {
    await window.shading.set(p);
    return Array.from((await window.shading.measure('color')).data);
  }, patch);
}

const hexColour = (hex: string) => [1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16) / 255);

// the light from the viewer's right (view space +x): n.l is the view normal's x
const SIDE_LIGHT = { lightFollowsCamera: true, lightAzimuth: 90, lightElevation: 0 } as const;

test('one scale and a huge a give the two-tone step sign(n . l) on a sphere: 0 where n.l < 0, the diffuse colour where n.l > 0', async ({
  page,
}) => {
  const log = await openApp(page, 'model=sphere&mode=normal');
  const settings = await page.evaluate(() => window.shading.get());
  // the normal view's colour is 0.5 n + 0.5 in view space: n per pixel
  const normals = await colours(page, { mode: 'normal', ...SIDE_LIGHT });
  const step = await colours(page, {
    mode: 'exaggerated-shading',
    exaggeratedScales: 1,
    exaggeratedSigma0: 0.25,
    exaggeration: 1000,
    ...SIDE_LIGHT,
  });
  const diffuse = hexColour(settings.diffuseColor);
  let [lit, dark, largestLit, largestDark] = [0, 0, 0, 0];
  for (let i = 0; i < normals.length / 4; i++) {
    if (normals[4 * i + 3] !== 1) continue; // background
    const nl = 2 * normals[4 * i] - 1; // n . l with l = +x
    // clear of the terminator, where the smoothed n_0 and the interpolated n may disagree in sign
    if (Math.abs(nl) < 0.05) continue;
    const expected = nl > 0 ? diffuse : [0, 0, 0];
    const off = Math.max(...[0, 1, 2].map((c) => Math.abs(step[4 * i + c] - expected[c])));
    if (nl > 0) [lit, largestLit] = [lit + 1, Math.max(largestLit, off)];
    else [dark, largestDark] = [dark + 1, Math.max(largestDark, off)];
  }
  console.log(`two-tone step: ${lit} lit pixels (largest difference ${largestLit}), ${dark} dark (${largestDark})`);
  expect(lit).toBeGreaterThan(20_000);
  expect(dark).toBeGreaterThan(20_000);
  expect(largestLit).toBeLessThanOrEqual(1 / 255);
  expect(largestDark).toBeLessThanOrEqual(1 / 255);
  expect(log.errors).toEqual([]);
});

test('at zero strength (one scale, sigma_0 = 0, a = 1) it is its base shading, the unexaggerated 0.5 + 0.5 n . l, on the bunny', async ({
  page,
}) => {
  const log = await openApp(page, 'model=bunny&mode=normal');
  const diffuse = hexColour((await page.evaluate(() => window.shading.get())).diffuseColor);
  const normals = await colours(page, { mode: 'normal', ...SIDE_LIGHT });
  const off = { mode: 'exaggerated-shading', exaggeratedScales: 1, exaggeratedSigma0: 0, exaggeration: 1, ...SIDE_LIGHT } as const;
  const zero = await colours(page, off);
  // the smallest smoothing there is, 0.25 edge lengths, already changes the picture
  const smoothed = await colours(page, { ...off, exaggeratedSigma0: 0.25 });
  let [pixels, largest, largestSmoothed] = [0, 0, 0];
  for (let i = 0; i < normals.length / 4; i++) {
    if (normals[4 * i + 3] !== 1) continue; // background
    pixels++;
    const nl = 2 * normals[4 * i] - 1; // n . l with l = +x
    for (let c = 0; c < 3; c++) {
      const base = (0.5 + 0.5 * nl) * diffuse[c];
      largest = Math.max(largest, Math.abs(zero[4 * i + c] - base));
      largestSmoothed = Math.max(largestSmoothed, Math.abs(smoothed[4 * i + c] - base));
    }
  }
  console.log(
    `zero strength: ${pixels} pixels, largest difference from (0.5 + 0.5 n.l) L_d ${largest}; at sigma_0 0.25 ${largestSmoothed}`,
  );
  expect(pixels).toBeGreaterThan(20_000);
  expect(largest).toBeLessThanOrEqual(1 / 255);
  expect(largestSmoothed).toBeGreaterThan(2 / 255);
  expect(log.errors).toEqual([]);
});

test('a = 0 is flat: c = 0.5 at every pixel of the bunny, whatever the scales', async ({ page }) => {
  const log = await openApp(page, 'model=bunny&mode=exaggerated-shading');
  const diffuse = hexColour((await page.evaluate(() => window.shading.get())).diffuseColor);
  const flat = await colours(page, { mode: 'exaggerated-shading', exaggeration: 0, exaggeratedScales: 4 });
  const shaded = await colours(page, { mode: 'exaggerated-shading', exaggeration: 8, exaggeratedScales: 4 });
  let [pixels, largest, spread] = [0, 0, 0];
  for (let i = 0; i < flat.length / 4; i++) {
    if (flat[4 * i + 3] !== 1) continue;
    pixels++;
    for (let c = 0; c < 3; c++) {
      largest = Math.max(largest, Math.abs(flat[4 * i + c] - 0.5 * diffuse[c]));
      spread = Math.max(spread, Math.abs(shaded[4 * i + c] - 0.5 * diffuse[c]));
    }
  }
  console.log(`a = 0: ${pixels} pixels, largest difference from 0.5 L_d ${largest}; at a = 8 up to ${spread}`);
  expect(pixels).toBeGreaterThan(20_000);
  expect(largest).toBeLessThanOrEqual(1e-6);
  expect(spread).toBeGreaterThan(0.3); // and with a > 0 the scales do shade
  expect(log.errors).toEqual([]);
});

test('its per-scale normals are attributes only while it is shown, one per scale, on the side that shows it', async ({ page }) => {
  const log = await openApp(page, 'model=bunny&mode=lambert');
  const attributes = () => page.evaluate(() => window.shading.resources().attributes);
  expect(await attributes()).toEqual(['normal', 'position']);
  await page.evaluate(() => window.shading.set({ mode: 'exaggerated-shading', exaggeratedScales: 3 }));
  expect(await attributes()).toEqual(['normal', 'position', 'scaleNormal0', 'scaleNormal1', 'scaleNormal2']);
  await page.evaluate(() => window.shading.set({ exaggeratedScales: 5 }));
  expect(await attributes()).toEqual(['normal', 'position', ...[0, 1, 2, 3, 4].map((i) => `scaleNormal${i}`)]);
  // the left side of a comparison reads its own
  await page.evaluate(() => window.shading.set({ mode: 'lambert', compare: 'side-by-side', compareLeftMode: 'exaggerated-shading' }));
  expect(await attributes()).toEqual(['normal', 'position', ...[0, 1, 2, 3, 4].map((i) => `scaleNormalLeft${i}`)]);
  await page.evaluate(() => window.shading.set({ compare: 'off', mode: 'blinn-phong' }));
  expect(await attributes()).toEqual(['normal', 'position']);
  expect(log.errors).toEqual([]);
});

test(`more than ${MAX_EXAGGERATED_SCALES} scales are clamped with a warning, and the probe shows the shade c`, async ({ page }) => {
  const log = await openApp(page, `model=sphere&mode=exaggerated-shading&exaggeratedScales=20&exaggeratedSigma0=0.25`);
  expect((await page.evaluate(() => window.shading.get())).exaggeratedScales).toBe(MAX_EXAGGERATED_SCALES);
  expect(log.warnings.join('\n')).toMatch(/exaggeratedScales.*clamped to 8/);
  const attributes = await page.evaluate(() => window.shading.resources().attributes);
  expect(attributes.filter((name) => name.startsWith('scaleNormal'))).toHaveLength(MAX_EXAGGERATED_SCALES);
  const reading = (await page.evaluate(() => window.shading.probe(400, 300)))!;
  expect(reading.covered).toBe(true);
  expect(reading.peerCurvature).toBeGreaterThanOrEqual(0);
  expect(reading.peerCurvature).toBeLessThanOrEqual(1);
  await expect(page.locator('.pixel-probe')).toContainText('the shade');
  expect(log.errors).toEqual([]);
});

test('either side of a comparison: each half draws its own scales and a, as when both sides show them', async ({ page }) => {
  const log = await openApp(page, 'model=bunny&mode=exaggerated-shading&compare=side-by-side&compareLeftMode=exaggerated-shading');
  const set = (patch: Partial<Settings>) =>
    page.evaluate(async (p) => {
      await window.shading.set(p);
      await window.shading.ready();
    }, patch);
  await set({ exaggeration: 8, exaggeratedScales: 5, left: { exaggeration: 20, exaggeratedScales: 3 } });
  const mixed = await canvasHalves(page);
  expect(await page.evaluate(() => window.shading.resources().attributes)).toEqual([
    'normal',
    'position',
    ...[0, 1, 2, 3, 4].map((i) => `scaleNormal${i}`),
    ...[0, 1, 2].map((i) => `scaleNormalLeft${i}`),
  ]);
  await set({ exaggeration: 20, exaggeratedScales: 3, left: {} });
  const bothLeft = await canvasHalves(page);
  await set({ exaggeration: 8, exaggeratedScales: 5, left: {} });
  const bothRight = await canvasHalves(page);
  const result = {
    left: largestDifference(mixed.left, bothLeft.left),
    right: largestDifference(mixed.right, bothRight.right),
    sidesDiffer: largestDifference(mixed.left, bothRight.left),
  };
  console.log(`side by side, largest 8-bit differences: ${JSON.stringify(result)}`);
  expect(result.left).toBeLessThanOrEqual(1);
  expect(result.right).toBeLessThanOrEqual(1);
  expect(result.sidesDiffer).toBeGreaterThan(20);
  expect(log.errors).toEqual([]);
});
