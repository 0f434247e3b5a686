import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages, expectCleanConsole, type Pixels, columnsDifference } from './support/appPage.ts';
import { divergingColor } from '../../src/render/divergingColormap.ts';

test('each side has its own parameters: the left half equals a plain rendering with the left values', async ({ page }) => {
  const log = await openApp(
    page,
    'model=bumpy&mode=enhanced-blinn-phong&compare=split&compareLeftMode=enhanced-blinn-phong&left.sigma=4&left.lambdaSharp=0.5',
  );
  const split = await snapshotPixels(page);
  await expect(page.locator('.compare-label--left')).toHaveText('Enhanced Blinn-Phong (sigma 4, lambda sharpen 0.5)');
  await expect(page.locator('.compare-label--right')).toHaveText('Enhanced Blinn-Phong');

  await page.evaluate(() => window.shading.set({ compare: 'off' }));
  const right = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ sigma: 4, lambdaSharp: 0.5 }));
  const left = await snapshotPixels(page);

  const divider = Math.round(split.width * 0.5);
  expect(columnsDifference(split, left, 0, divider - 1)).toBeLessThanOrEqual(1);
  expect(columnsDifference(split, right, divider + 1, split.width)).toBeLessThanOrEqual(1);
  // the two parameter sets really draw different pictures on the left half
  expect(columnsDifference(left, right, 0, divider - 1)).toBeGreaterThan(10);
  expectCleanConsole(log);
});

test("the left side's parameters round-trip through the URL and are validated there", async ({ page }) => {
  const log = await openApp(page, 'model=torus&compare=side-by-side&left.lambdaSharp=0&left.sigma=1e9&left.cameraAzimuth=10&left.bogus=1');
  const settings = await page.evaluate(() => window.shading.get());
  // sigma clamps to its range; the camera is shared and unknown names are ignored
  expect(settings.left).toEqual({ lambdaSharp: 0, sigma: 10 });
  for (const key of ['left.sigma', 'left.cameraAzimuth', 'left.bogus']) {
    expect(
      log.warnings.some((w) => w.includes(`"${key}"`)),
      `warning about ${key}`,
    ).toBe(true);
  }
  expect(log.errors).toEqual([]);

  await page.evaluate(() => window.shading.set({ left: { lambdaSharp: 1, alpha: 3 } }));
  await page.waitForFunction(() => window.location.search.includes('left.alpha=3'));
  const url = page.url();
  expect(url).not.toContain('left.sigma'); // a patch replaces the left side's values as a whole
  const picture = await snapshotPixels(page);
  const state = await page.evaluate(() => window.shading.get());

  await page.goto('about:blank');
  await openApp(page, url.split('?')[1]);
  expect(await page.evaluate(() => window.shading.get())).toEqual(state);
  expect(compareImages(picture, await snapshotPixels(page), 2).differingFraction).toBeLessThan(0.001);
});

test('"edit side: left" points the shading controls at the left side only', async ({ page }) => {
  // an enhanced left side: the panel shows the sharpening controls only where they act
  await openApp(page, 'model=sphere&tessellation=10000&compare=split&compareLeftMode=enhanced-gooch');
  await page.locator('.lil-title', { hasText: 'Compare' }).click();
  await page.locator('.lil-controller', { hasText: 'edit side' }).locator('select').selectOption('left');
  await expect(page.locator('.lil-title', { hasText: 'Enhancement — left side' })).toBeVisible();
  const field = page.locator('.lil-controller', { hasText: 'lambda sharpen' }).locator('input');
  await field.fill('0.25');
  await field.press('Enter');
  await page.evaluate(() => window.shading.ready());
  let settings = await page.evaluate(() => window.shading.get());
  expect(settings.left).toEqual({ lambdaSharp: 0.25 });
  expect(settings.lambdaSharp).toBe(2);

  await page.locator('.lil-controller', { hasText: 'left = right' }).locator('button').click();
  await page.evaluate(() => window.shading.ready());
  settings = await page.evaluate(() => window.shading.get());
  expect(settings.left).toEqual({});
  await expect(field).toHaveValue('2');
});

test('the left side gets its own smoothed-normal buffer only while its sigma differs and it is shown', async ({ page }) => {
  await openApp(page, 'model=bumpy&mode=enhanced-gooch&compare=split&compareLeftMode=enhanced-gooch');
  const attributes = () => page.evaluate(() => window.shading.resources().attributes);
  expect(await attributes()).not.toContain('smoothNormalLeft');

  await page.evaluate(() => window.shading.set({ left: { sigma: 5 } }));
  expect(await attributes()).toContain('smoothNormalLeft');
  const withOwnSigma = await snapshotPixels(page);

  await page.evaluate(() => window.shading.set({ compareLeftMode: 'gooch' })); // plain left reads no smoothed normals
  expect(await attributes()).not.toContain('smoothNormalLeft');

  await page.evaluate(() => window.shading.set({ compareLeftMode: 'enhanced-gooch' }));
  expect(await attributes()).toContain('smoothNormalLeft');
  expect(compareImages(withOwnSigma, await snapshotPixels(page), 1).differingFraction).toBe(0);

  await page.evaluate(() => window.shading.set({ compare: 'off' }));
  expect(await attributes()).not.toContain('smoothNormalLeft');
});

/** The difference view's expected colour: right minus left display luminance, times the gain. */
function expectedDifference(right: Pixels, left: Pixels, gain: number): Pixels {
  const data = new Uint8Array(right.data.length);
  for (let i = 0; i < data.length; i += 4) {
    const luminance = (p: Pixels) => (0.2126 * p.data[i] + 0.7152 * p.data[i + 1] + 0.0722 * p.data[i + 2]) / 255;
    const color = divergingColor(gain * (luminance(right) - luminance(left)));
    for (let c = 0; c < 3; c++) data[i + c] = Math.round(255 * color[c]);
    data[i + 3] = 255;
  }
  return { width: right.width, height: right.height, data };
}

test('difference view: grey where the sides agree, and right minus left luminance times the gain elsewhere', async ({ page }) => {
  const log = await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong&compare=difference&compareLeftMode=enhanced-blinn-phong');
  expect(await page.evaluate(() => window.shading.resources().differencePass)).toBe(true);
  await expect(page.locator('.compare-label--right')).toHaveText('Enhanced Blinn-Phong − Enhanced Blinn-Phong: luminance × 4');
  const same = await snapshotPixels(page);
  const grey = divergingColor(0).map((v) => Math.round(255 * v));
  let worst = 0;
  for (let i = 0; i < same.data.length; i += 4) {
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(same.data[i + c] - grey[c]));
  }
  expect(worst, "identical sides give the map's centre everywhere").toBeLessThanOrEqual(1);

  await page.evaluate(() => window.shading.set({ compareLeftMode: 'blinn-phong', differenceGain: 8 }));
  const difference = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ compare: 'off' }));
  expect(await page.evaluate(() => window.shading.resources().differencePass)).toBe(false);
  const enhanced = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ mode: 'blinn-phong' }));
  const plain = await snapshotPixels(page);

  const expected = expectedDifference(enhanced, plain, 8);
  // 8-bit inputs times a gain of 8 leave about 8/255 of rounding in the value
  const { differingFraction } = compareImages(difference, expected, 12);
  expect(differingFraction).toBeLessThan(0.01);
  // and the enhancement shows: a visible share of the model is not grey
  const notGrey = compareImages(difference, same, 12).differingFraction;
  expect(notGrey).toBeGreaterThan(0.05);
  expectCleanConsole(log);
});

test('the curvature legend names each side that shows curvature, with its own estimator and range', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-blinn-phong&compare=split&compareLeftMode=curvature');
  const caption = page.locator('.curvature-legend figcaption');
  await expect(caption).toHaveText('left: mean curvature × model radius of n — vertex tensors of n and n_s (Rusinkiewicz)');
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-curvature', left: { curvatureMethod: 'hessian', curvatureRange: 5 } }));
  await expect(caption).toHaveText(
    "left: mean curvature × model radius of n — Hessian of depth (Sobel, 2 passes); right: mean curvature × model radius of n' — vertex tensors of n and n_s (Rusinkiewicz)",
  );
  await expect(page.locator('.curvature-legend')).toContainText('−5 / 10 concave');
  await page.evaluate(() => window.shading.set({ compareLeftMode: 'toon' }));
  await expect(caption).toHaveText("right: mean curvature × model radius of n' — vertex tensors of n and n_s (Rusinkiewicz)");
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-gooch' }));
  await expect(page.locator('.curvature-legend')).toBeHidden();
});
