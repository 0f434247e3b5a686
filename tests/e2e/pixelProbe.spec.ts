import { test, expect } from './support/test.ts';
import { openApp, expectCleanConsole } from './support/appPage.ts';

test("the probe at the centre of a sphere facing the camera reads n = (0, 0, 1), k = 1 and the method's P and G", async ({ page }) => {
  const log = await openApp(page, 'model=sphere&tessellation=40000&mode=enhanced-blinn-phong&lambdaCurv=0.5&alpha=1.5');
  const reading = (await page.evaluate(() => window.shading.probe(400, 300)))!;
  expect(reading.covered).toBe(true);
  expect(reading.side).toBeNull();
  expect(reading.normal[2]).toBeGreaterThan(0.9999);
  expect(reading.smoothedNormal[2]).toBeGreaterThan(0.9999);
  // a sphere's mean curvature x radius is 1 everywhere
  expect(reading.curvatureOfNormal).toBeCloseTo(1, 1);
  expect(reading.curvatureOfSharpened).toBeCloseTo(1, 1);
  const P = Math.pow(0.5 * Math.abs(reading.curvatureOfSharpened), 1.5);
  expect(reading.curvatureMapping).toBeCloseTo(P, 5);
  const d = reading.deltaOfSharpened;
  expect(reading.reflectanceScale).toBeCloseTo(d / (d + (1 - d) * Math.exp(P)), 5);
  // rho_d = n.l: the light direction comes from the settings' azimuth and elevation
  expect(d).toBeGreaterThan(0);
  expect(d).toBeLessThan(1);
  expectCleanConsole(log);
});

test("the probe's n' and k(n') are those of the sharpening formula and of the curvature read-back", async ({ page }) => {
  // n' is formed at the vertices and interpolated, n and n_s are interpolated: at a pixel the
  // formula on n and n_s differs from n' by the interpolation alone (about 2e-3 here at lambda 3).
  await openApp(page, 'model=bumpy&mode=enhanced-gooch&lambdaSharp=3');
  const reading = (await page.evaluate(() => window.shading.probe(300, 300)))!;
  expect(reading.covered).toBe(true);
  const { normal: n, smoothedNormal: s, sharpenedNormal: sharpened } = reading;
  const raw = n.map((c, i) => c + 3 * (c - s[i]));
  const length = Math.hypot(...raw);
  expect(Math.hypot(...sharpened)).toBeCloseTo(1, 5);
  raw.forEach((c, i) => expect(Math.abs(sharpened[i] - c / length)).toBeLessThan(0.01));
  // the curvature view of the same pixel: measure() is row 0 at the bottom, in drawing-buffer pixels
  const curvature = await page.evaluate(async () => {
    const image = await window.shading.measure('curvature');
    const ratio = image.width / window.innerWidth;
    const x = Math.floor(300 * ratio);
    const y = image.height - 1 - Math.floor(300 * ratio);
    return image.data[4 * (y * image.width + x)];
  });
  expect(reading.curvatureOfSharpened).toBeCloseTo(curvature, 4);
  // Gooch's delta is the blend weight t = (1 + n.l) / 2
  expect(reading.deltaOfSharpened).toBeGreaterThanOrEqual(0);
  expect(reading.deltaOfSharpened).toBeLessThanOrEqual(1);
});

test('the probe knows the background and the comparison side it is on', async ({ page }) => {
  await openApp(page, 'model=bumpy&mode=enhanced-toon&compare=split&left.sigma=0');
  expect((await page.evaluate(() => window.shading.probe(5, 5)))!.covered).toBe(false);
  expect(await page.evaluate(() => window.shading.probe(-1, 5))).toBeNull();
  const left = (await page.evaluate(() => window.shading.probe(360, 300)))!;
  const right = (await page.evaluate(() => window.shading.probe(440, 300)))!;
  expect([left.side, left.mode]).toEqual(['left', 'toon']);
  expect([right.side, right.mode]).toEqual(['right', 'enhanced-toon']);
  // sigma 0 on the left: n_s is the unsmoothed vertex normal, within interpolation of n;
  // sigma 2 on the right smooths the bumps away
  const gap = (r: typeof left) => Math.hypot(...r.smoothedNormal.map((c, i) => c - r.normal[i]));
  expect(gap(left)).toBeLessThan(0.01);
  expect(gap(right)).toBeGreaterThan(0.03);
});

test('a click on the model shows the probe panel with the values; Escape closes it; a drag does not probe', async ({ page }) => {
  const log = await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-blinn-phong');
  const panel = page.locator('.pixel-probe');
  await expect(panel).toBeHidden();
  // a drag orbits: no probe
  await page.mouse.move(300, 300);
  await page.mouse.down();
  await page.mouse.move(360, 320, { steps: 4 });
  await page.mouse.up();
  await expect(panel).toBeHidden();

  await page.mouse.click(400, 300);
  await expect(panel).toBeVisible();
  await expect(panel.locator('dd').first()).toHaveText('Enhanced Blinn-Phong');
  const reading = (await page.evaluate(() => window.shading.probe(400, 300)))!;
  await expect(panel).toContainText(`(${reading.normal.map((c) => c.toFixed(3)).join(', ')})`);
  await expect(panel).toContainText('n′ = normalize(n + 2 (n − n_s))');
  await expect(page.locator('.pixel-probe__marker')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(panel).toBeHidden();

  await page.mouse.click(5, 5);
  await expect(panel).toContainText('background: no surface here');
  await panel.getByRole('button', { name: 'close the pixel probe' }).click();
  await expect(panel).toBeHidden();
  expectCleanConsole(log);
});

test('an open probe follows changes: a new mode or parameter is read again at the same pixel', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-blinn-phong');
  await page.mouse.click(400, 300);
  const panel = page.locator('.pixel-probe');
  await expect(panel.locator('dd').first()).toHaveText('Enhanced Blinn-Phong');
  await page.evaluate(() => window.shading.set({ mode: 'toon', lambdaSharp: 4 }));
  await expect(panel.locator('dd').first()).toHaveText('Toon');
  await expect(panel).toContainText('n′ = normalize(n + 4 (n − n_s))');
  await page.keyboard.press('Escape');
  await page.evaluate(() => window.shading.set({ mode: 'gooch' }));
  // a refresh would be marked pending within set(); none is, or it has finished
  await expect(panel).not.toHaveAttribute('data-reading', 'pending');
  await expect(panel).toBeHidden();
});

test('on a portrait canvas the probe reads the pixel as drawn (no side-by-side zoom outside side by side)', async ({ page }) => {
  await page.setViewportSize({ width: 360, height: 640 });
  await openApp(page, 'model=bumpy&mode=enhanced-toon');
  for (const [x, y] of [
    [180, 320],
    [120, 250],
  ]) {
    const reading = (await page.evaluate(([px, py]) => window.shading.probe(px, py), [x, y]))!;
    const curvature = await page.evaluate(
      async ([px, py]) => {
        const image = await window.shading.measure('curvature');
        const ratio = image.width / window.innerWidth;
        const row = image.height - 1 - Math.floor(py * ratio);
        return image.data[4 * (row * image.width + Math.floor(px * ratio))];
      },
      [x, y],
    );
    expect(reading.covered).toBe(true);
    expect(reading.curvatureOfSharpened).toBeCloseTo(curvature, 4);
  }
});
