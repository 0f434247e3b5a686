import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, columnsDifference } from './support/appPage.ts';

test('split view: plain style left of the divider, enhanced right, labelled, sharing camera and light', async ({ page }) => {
  await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong&compare=split&splitPosition=0.4');
  const split = await snapshotPixels(page);
  await expect(page.locator('.compare-label--left')).toHaveText('Blinn-Phong');
  await expect(page.locator('.compare-label--right')).toHaveText('Enhanced Blinn-Phong');
  await page.evaluate(() => window.shading.set({ compare: 'off', mode: 'blinn-phong' }));
  const plain = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-blinn-phong' }));
  const enhanced = await snapshotPixels(page);
  const divider = Math.round(split.width * 0.4);
  expect(columnsDifference(split, plain, 0, divider - 1)).toBeLessThanOrEqual(1);
  expect(columnsDifference(split, enhanced, divider + 1, split.width)).toBeLessThanOrEqual(1);
  // and the two halves really differ from each other's mode
  expect(columnsDifference(split, enhanced, 0, divider - 1)).toBeGreaterThan(20);
});

test('dragging the divider moves the split', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&compare=split');
  const divider = page.locator('.compare-divider');
  const box = (await divider.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + 200);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 160, box.y + 200, { steps: 4 });
  await page.mouse.up();
  await page.evaluate(() => window.shading.ready());
  const position = await page.evaluate(() => window.shading.get().splitPosition);
  expect(position).toBeGreaterThan(0.25);
  expect(position).toBeLessThan(0.35);
});

test('side by side: two labelled views of the same model', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-gooch&compare=side-by-side&compareLeftMode=normal');
  await expect(page.locator('.compare-label--left')).toHaveText('Normals');
  await expect(page.locator('.compare-label--right')).toHaveText('Enhanced Gooch');
  const pixels = await snapshotPixels(page);
  // each half shows a whole sphere: the centre of each half is on the model, not background
  const background = [pixels.data[0], pixels.data[1], pixels.data[2]];
  for (const x of [pixels.width / 4, (3 * pixels.width) / 4]) {
    const i = 4 * (Math.round(pixels.height / 2) * pixels.width + Math.round(x));
    expect([pixels.data[i], pixels.data[i + 1], pixels.data[i + 2]]).not.toEqual(background);
  }
  // the left centre is the normal view's (0.5, 0.5, 1)
  const i = 4 * (Math.round(pixels.height / 2) * pixels.width + Math.round(pixels.width / 4));
  expect(pixels.data[i + 2]).toBeGreaterThan(250);
});
