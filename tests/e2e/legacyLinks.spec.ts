/**
 * Links of the old format (v=1) gave sigma and exaggerated shading's sigma_0 in mean edge
 * lengths of their mesh; they open with the same widths in per cent of the model radius and
 * the address bar is rewritten in the current format (issue 24).
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { compareImages, openApp, snapshotPixels } from './support/appPage.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { writePlyBinary } from './support/badInputCorpus.ts';

/** What a v=1 width becomes on the shown mesh: edge lengths x (mean edge / radius) in per cent, 4 digits. */
async function converted(page: Page, edgeLengths: number): Promise<number> {
  const info = (await page.evaluate(() => window.shading.modelInfo()))!;
  return Number(((edgeLengths * 100 * info.meanEdgeLength) / info.radius).toPrecision(4));
}

test('a v=1 link opens with its sigma converted for its model, draws what the converted link draws, and the address is rewritten as v=2', async ({
  page,
}) => {
  const log = await openApp(page, 'v=1&model=wave&tessellation=10000&sigma=3&mode=enhanced-gooch');
  const sigma = await converted(page, 3);
  // the wave at 10k: a mean edge of 2.37 % of its radius
  expect(sigma).toBeGreaterThan(6.5);
  expect(sigma).toBeLessThan(7.7);
  expect(await page.evaluate(() => window.shading.get().sigma)).toBe(sigma);
  await expect.poll(() => new URL(page.url()).searchParams.get('v')).toBe('2');
  expect(new URL(page.url()).searchParams.get('sigma')).toBe(String(sigma));
  expect(new URL(page.url()).searchParams.get('mode')).toBe('enhanced-gooch');
  // v=1 had no detail floor: the link keeps drawing without one
  expect(new URL(page.url()).searchParams.get('detailSigma')).toBe('0');
  expect(log.errors).toEqual([]);
  const fromOldLink = await snapshotPixels(page);

  await openApp(page, `model=wave&tessellation=10000&sigma=${sigma}&detailSigma=0&mode=enhanced-gooch`);
  expect(compareImages(fromOldLink, await snapshotPixels(page), 0).differingFraction).toBe(0);
  // and not what the old number read as per cent draws
  await page.evaluate(() => window.shading.set({ sigma: 3 }));
  expect(compareImages(fromOldLink, await snapshotPixels(page), 2).differingFraction).toBeGreaterThan(0.01);
});

test("a v=1 link's left side and exaggerated sigma_0 are converted too; a bad old width is refused by name", async ({ page }) => {
  const log = await openApp(
    page,
    'v=1&model=bumpy&compare=split&compareLeftMode=enhanced-blinn-phong&left.sigma=1&exaggeratedSigma0=0.5&left.exaggeratedSigma0=abc',
  );
  const settings = await page.evaluate(() => window.shading.get());
  expect(settings.left.sigma).toBe(await converted(page, 1));
  expect(settings.exaggeratedSigma0).toBe(await converted(page, 0.5));
  expect(settings.left.exaggeratedSigma0).toBeUndefined();
  expect(settings.sigma).toBe(await converted(page, 2)); // not named: v=1's default of 2 edge lengths, converted
  expect(settings.detailSigma).toBe(0);
  expect(log.warnings.some((w) => w.includes('left.exaggeratedSigma0="abc" of a v=1 link must be a number of edge lengths'))).toBe(true);
  await expect.poll(() => new URL(page.url()).searchParams.get('left.sigma')).toBe(String(settings.left.sigma));
  expect(new URL(page.url()).searchParams.get('v')).toBe('2');
});

test('a v=2 link and a link without v keep their sigma as it is; a v=1 link without widths is still rewritten', async ({ page }) => {
  await openApp(page, 'v=2&model=torus&sigma=2');
  expect(await page.evaluate(() => window.shading.get().sigma)).toBe(2);
  await openApp(page, 'model=torus&sigma=2');
  expect(await page.evaluate(() => window.shading.get().sigma)).toBe(2);
  await openApp(page, 'v=1&model=torus&mode=toon');
  await expect.poll(() => new URL(page.url()).searchParams.get('v')).toBe('2');
  expect(new URL(page.url()).searchParams.get('mode')).toBe('toon');
  // a v=1 link without widths drew with v=1's default sigma, 2 edge lengths, and no floor
  expect(await page.evaluate(() => window.shading.get().sigma)).toBe(await converted(page, 2));
  expect(await page.evaluate(() => window.shading.get().detailSigma)).toBe(0);
});

test('a v=1 link that downloads a model converts with that model, not the built-in one shown first', async ({ page }) => {
  const host = 'https://models.test.invalid';
  const body = Buffer.from(writePlyBinary(createSphere(1, 4)));
  await page.route(`${host}/**`, (route) =>
    route.fulfill({ status: 200, body, headers: { 'access-control-allow-origin': '*', 'content-type': 'application/octet-stream' } }),
  );
  await openApp(page, `v=1&sigma=2&model=${encodeURIComponent(`${host}/sphere.ply`)}`);
  await page.waitForFunction(() => (document.querySelector('.model-status') as HTMLElement).dataset.state === 'loaded');
  await page.evaluate(() => window.shading.ready());
  expect((await page.evaluate(() => window.shading.modelInfo()))!.triangleCount).toBe(5120);
  const sigma = await converted(page, 2);
  expect(await page.evaluate(() => window.shading.get().sigma)).toBe(sigma);
  // the icosphere of level 4 has a mean edge of about 3.9 % of its radius; bumpy's is 1.36 %
  expect(sigma).toBeGreaterThan(6);
  await expect.poll(() => new URL(page.url()).searchParams.get('sigma')).toBe(String(sigma));
  expect(new URL(page.url()).searchParams.get('model')).toBe(`${host}/sphere.ply`);
});
