/**
 * What the app does where an engine lacks a feature (docs/engines.md), tested here by hiding
 * the feature from Chromium; the fallbacks that Firefox and WebKit take themselves are tested
 * in them (node scripts/engines.mjs).
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages } from './support/appPage.ts';

/** Makes WebGL2 contexts report `names` as unsupported (getExtension null, not listed). */
async function hideExtensions(page: Page, names: string[]): Promise<void> {
  await page.addInitScript((hidden) => {
    const proto = WebGL2RenderingContext.prototype;
    const getExtension = proto.getExtension as (this: WebGL2RenderingContext, name: string) => unknown;
    const getSupportedExtensions = proto.getSupportedExtensions;
    proto.getExtension = function (this: WebGL2RenderingContext, name: string) {
      return hidden.includes(name) ? null : getExtension.call(this, name);
    } as typeof proto.getExtension;
    proto.getSupportedExtensions = function (this: WebGL2RenderingContext) {
      return (getSupportedExtensions.call(this) ?? []).filter((name) => !hidden.includes(name));
    };
  }, names);
}

const HESSIAN = 'model=torus&tessellation=10000&mode=curvature&curvatureMethod=hessian&cameraElevation=30';

test('without EXT_color_buffer_float: the Hessian pass draws into half floats, and float read-backs say what is missing', async ({
  page,
  browser,
}) => {
  // the picture with the extension, for comparison
  const withIt = await browser.newPage({ viewport: { width: 800, height: 600 } });
  await openApp(withIt, HESSIAN);
  const reference = await snapshotPixels(withIt);
  await withIt.close();

  await hideExtensions(page, ['EXT_color_buffer_float']);
  const log = await openApp(page, HESSIAN);
  expect(
    await page.evaluate(() => document.createElement('canvas').getContext('webgl2')!.getExtension('EXT_color_buffer_float')),
  ).toBeNull();
  const picture = await snapshotPixels(page);
  // half floats hold the depth gradient to about 3 significant digits: the same picture
  expect(compareImages(reference, picture, 8).differingFraction).toBeLessThan(0.01);
  const readBack = await page.evaluate(() =>
    window.shading.measure('curvature').then(
      () => 'resolved',
      (error: Error) => error.message,
    ),
  );
  expect(readBack).toMatch(/needs EXT_color_buffer_float/);
  expect(log.errors).toEqual([]);
});
