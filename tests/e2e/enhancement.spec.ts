import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages } from './support/appPage.ts';

const pairs = [
  ['blinn-phong', 'enhanced-blinn-phong'],
  ['toon', 'enhanced-toon'],
  ['gooch', 'enhanced-gooch'],
] as const;

test('with lambdaCurv = 0 and lambdaSharp = 0 each enhanced style equals its plain style within 1/255', async ({ page }) => {
  await openApp(page, 'model=bumpy&lambdaCurv=0&lambdaSharp=0');
  for (const [plain, enhanced] of pairs) {
    await page.evaluate((mode) => window.shading.set({ mode }), plain);
    const plainPixels = await snapshotPixels(page);
    await page.evaluate((mode) => window.shading.set({ mode }), enhanced);
    const enhancedPixels = await snapshotPixels(page);
    expect(compareImages(plainPixels, enhancedPixels).maxDifference, `${enhanced} vs ${plain}`).toBeLessThanOrEqual(1);
  }
});

test('with the enhancement on each enhanced style visibly differs from its plain style', async ({ page }) => {
  await openApp(page, 'model=bumpy');
  for (const [plain, enhanced] of pairs) {
    await page.evaluate((mode) => window.shading.set({ mode }), plain);
    const plainPixels = await snapshotPixels(page);
    await page.evaluate((mode) => window.shading.set({ mode }), enhanced);
    const enhancedPixels = await snapshotPixels(page);
    expect(compareImages(plainPixels, enhancedPixels, 8).differingFraction, enhanced).toBeGreaterThan(0.05);
  }
});

/** Mean |I - mean of its 3x3 neighbours| of luminance over fully covered pixels: fine-detail contrast. */
async function localContrast(page: import('@playwright/test').Page): Promise<number> {
  return page.evaluate(async () => {
    const image = await window.shading.measure('color');
    const { width, height, data } = image;
    const luminance = new Float32Array(width * height);
    for (let i = 0; i < width * height; i++)
      luminance[i] = data[4 * i + 3] === 1 ? 0.299 * data[4 * i] + 0.587 * data[4 * i + 1] + 0.114 * data[4 * i + 2] : NaN;
    let sum = 0;
    let count = 0;
    for (let y = 1; y < height - 1; y++) {
      for (let x = 1; x < width - 1; x++) {
        let neighbours = 0;
        for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (dx || dy) neighbours += luminance[(y + dy) * width + x + dx];
        const value = Math.abs(luminance[y * width + x] - neighbours / 8);
        if (Number.isFinite(value)) {
          sum += value;
          count++;
        }
      }
    }
    return sum / count;
  });
}

test('raising lambdaSharp raises the local contrast of fine detail', async ({ page }) => {
  // lambdaCurv = 0 isolates the unsharp mask from the reflectance scaling.
  await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong&lambdaCurv=0&lambdaSharp=0');
  const contrasts: number[] = [];
  for (const lambdaSharp of [0, 1, 3]) {
    await page.evaluate((value) => window.shading.set({ lambdaSharp: value }), lambdaSharp);
    contrasts.push(await localContrast(page));
  }
  console.log('local contrast at lambdaSharp 0, 1, 3:', contrasts.map((c) => c.toFixed(5)).join(', '));
  expect(contrasts[1]).toBeGreaterThan(contrasts[0] * 1.15);
  expect(contrasts[2]).toBeGreaterThan(contrasts[1] * 1.15);
});
