import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages } from './support/appPage.ts';

test('the app survives WebGL context loss and comes back with the same state and picture', async ({ page }) => {
  const log = await openApp(page, 'model=torus&tessellation=10000&mode=curvature&curvatureMethod=hessian&cameraElevation=30');
  const before = await snapshotPixels(page);
  const settingsBefore = await page.evaluate(() => window.shading.get());
  await page.evaluate(async () => {
    const canvas = document.getElementById('viewport') as HTMLCanvasElement;
    const gl = canvas.getContext('webgl2')!;
    const lose = gl.getExtension('WEBGL_lose_context')!;
    // the app asks for the context back itself (the browser would not give it back unasked)
    const restored = new Promise((resolve) => canvas.addEventListener('webglcontextrestored', resolve, { once: true }));
    lose.loseContext();
    await restored;
  });
  await expect(page.locator('.status-message')).toContainText('context was lost');
  await page.evaluate(() => window.shading.ready());
  const after = await snapshotPixels(page);
  expect(await page.evaluate(() => window.shading.get())).toEqual(settingsBefore);
  expect(compareImages(before, after, 2).differingFraction).toBeLessThan(0.001);
  // and it keeps working
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-gooch' }));
  const changed = await snapshotPixels(page);
  expect(compareImages(after, changed, 8).differingFraction).toBeGreaterThan(0.05);
  expect(log.errors.filter((e) => !/context/i.test(e))).toEqual([]);
});
