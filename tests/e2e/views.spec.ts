import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, pixelAt } from './support/appPage.ts';

test('normal view: the centre of a sphere facing the camera is (0.5, 0.5, 1.0)', async ({ page }) => {
  await openApp(page, 'model=sphere&mode=normal');
  const pixels = await snapshotPixels(page);
  const [r, g, b] = pixelAt(pixels, pixels.width / 2, pixels.height / 2);
  expect(Math.abs(r - 127.5)).toBeLessThanOrEqual(3);
  expect(Math.abs(g - 127.5)).toBeLessThanOrEqual(3);
  expect(b).toBeGreaterThanOrEqual(252);
});

test('enhanced normal view on the bumpy model differs from the plain one where detail is', async ({ page }) => {
  await openApp(page, 'model=bumpy&mode=normal');
  const plain = await snapshotPixels(page);
  const [r0, g0, b0] = pixelAt(plain, 0, 0);
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-normal' }));
  const enhanced = await snapshotPixels(page);
  let changed = 0;
  let covered = 0;
  for (let i = 0; i < plain.data.length; i += 4) {
    const background = plain.data[i] === r0 && plain.data[i + 1] === g0 && plain.data[i + 2] === b0;
    if (background) continue;
    covered++;
    const d =
      Math.abs(plain.data[i] - enhanced.data[i]) +
      Math.abs(plain.data[i + 1] - enhanced.data[i + 1]) +
      Math.abs(plain.data[i + 2] - enhanced.data[i + 2]);
    if (d > 12) changed++;
  }
  expect(covered).toBeGreaterThan(50_000);
  expect(changed / covered).toBeGreaterThan(0.2);
});
