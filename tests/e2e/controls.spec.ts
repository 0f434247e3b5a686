import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages, expectCleanConsole } from './support/appPage.ts';

test('moving a GUI control changes the picture and the settings', async ({ page }) => {
  const log = await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong');
  const before = await snapshotPixels(page);
  const field = page.locator('.lil-controller', { hasText: 'lambda sharpen' }).locator('input');
  await field.fill('5');
  await field.press('Enter');
  await page.evaluate(() => window.shading.ready());
  expect(await page.evaluate(() => window.shading.get().lambdaSharp)).toBe(5);
  const after = await snapshotPixels(page);
  expect(compareImages(before, after, 8).differingFraction).toBeGreaterThan(0.05);

  await page.locator('.lil-controller', { hasText: 'mode' }).first().locator('select').selectOption({ label: '2  Toon' });
  await page.evaluate(() => window.shading.ready());
  expect(await page.evaluate(() => window.shading.get().mode)).toBe('toon');
  expectCleanConsole(log);
});

test('the URL round-trips the state, and a reloaded link draws the same picture', async ({ page }) => {
  await openApp(page, 'model=torus');
  await page.evaluate(() =>
    window.shading.set({
      mode: 'enhanced-gooch',
      sigma: 3,
      lambdaSharp: 1.5,
      goochWarm: '#806000',
      lightAzimuth: -40,
      cameraElevation: 20,
    }),
  );
  await page.waitForFunction(() => window.location.search.includes('lightAzimuth'));
  const settings = await page.evaluate(() => window.shading.get());
  const picture = await snapshotPixels(page);
  const url = page.url();
  expect(url).toContain('mode=enhanced-gooch');
  expect(url).toContain('sigma=3');

  await page.goto('about:blank');
  await openApp(page, url.split('?')[1]);
  expect(await page.evaluate(() => window.shading.get())).toEqual(settings);
  const reloaded = await snapshotPixels(page);
  expect(compareImages(picture, reloaded, 2).differingFraction).toBeLessThan(0.001);
});

test('unknown or out-of-range URL values are ignored or clamped with a warning, never a crash', async ({ page }) => {
  const log = await openApp(page, 'model=sphere&mode=bogus&sigma=1e9&lambdaSharp=abc&nonsense=1&background=red');
  const settings = await page.evaluate(() => window.shading.get());
  expect(settings.mode).toBe('enhanced-blinn-phong');
  expect(settings.sigma).toBe(10);
  expect(settings.lambdaSharp).toBe(2);
  expect(settings.background).toBe('#4275fa');
  expect(log.errors).toEqual([]);
  for (const key of ['mode', 'sigma', 'lambdaSharp', 'nonsense', 'background']) {
    expect(
      log.warnings.some((w) => w.includes(`"${key}"`)),
      `warning about ${key}`,
    ).toBe(true);
  }
});

test('keys 0-9 and L select the modes as in the seed, M the mask, A the MatCap, [ and ] step through them', async ({ page }) => {
  await openApp(page, 'model=sphere');
  const cases: [string, string][] = [
    ['0', 'blinn-phong'],
    ['1', 'enhanced-blinn-phong'],
    ['2', 'toon'],
    ['3', 'enhanced-toon'],
    ['4', 'gooch'],
    ['5', 'enhanced-gooch'],
    ['6', 'curvature'],
    ['7', 'enhanced-curvature'],
    ['8', 'normal'],
    ['9', 'enhanced-normal'],
    ['m', 'mask'],
    ['a', 'matcap'],
    // last: ] and [ step from it
    ['l', 'lambert'],
  ];
  // an empty spot of the canvas (the top left holds the equations button)
  await page.locator('#viewport').click({ position: { x: 20, y: 300 } });
  for (const [key, mode] of cases) {
    await page.keyboard.press(key);
    expect(await page.evaluate(() => window.shading.get().mode), `key ${key}`).toBe(mode);
  }
  await page.keyboard.press(']');
  expect(await page.evaluate(() => window.shading.get().mode)).toBe('blinn-phong');
  await page.keyboard.press('[');
  expect(await page.evaluate(() => window.shading.get().mode)).toBe('lambert');
});

test('the seed-compatible preset sets one lambda for both uses and G in Blinn-Phong only', async ({ page }) => {
  await openApp(page, 'model=bumpy');
  await page.locator('.lil-gui button', { hasText: 'seed-compatible' }).click();
  await page.evaluate(() => window.shading.ready());
  const settings = await page.evaluate(() => window.shading.get());
  expect(settings).toMatchObject({
    lambdaSharp: 1.1,
    lambdaCurv: 1.1,
    linkLambdas: true,
    reflectanceScaling: 'blinn-phong-only',
    curvatureMethod: 'seed',
    ka: 0.1,
    kd: 0.6,
    ks: 0.3,
    shininess: 32,
  });
  await page.evaluate(() => window.shading.set({ lambdaSharp: 0.7 }));
  expect(await page.evaluate(() => window.shading.get().lambdaCurv)).toBe(0.7);
  // G only in Blinn-Phong: with sharpening off, enhanced toon is plain toon.
  await page.evaluate(() => window.shading.set({ lambdaSharp: 0, mode: 'toon' }));
  const plain = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ lambdaSharp: 0, lambdaCurv: 1.1, linkLambdas: false, mode: 'enhanced-toon' }));
  const enhanced = await snapshotPixels(page);
  expect(compareImages(plain, enhanced).maxDifference).toBeLessThanOrEqual(1);
});

test('changing sigma recomputes the smoothed normals in the Worker and changes the enhanced picture', async ({ page }) => {
  await openApp(page, 'model=bumpy&mode=enhanced-normal&sigma=0');
  const narrow = await snapshotPixels(page);
  // The page keeps drawing while the Worker smooths: frames are still delivered.
  const framesWhileSmoothing = await page.evaluate(async () => {
    let frames = 0;
    let counting = true;
    const count = () => {
      if (counting) {
        frames++;
        requestAnimationFrame(count);
      }
    };
    requestAnimationFrame(count);
    await window.shading.set({ sigma: 6 });
    counting = false;
    return frames;
  });
  expect(framesWhileSmoothing).toBeGreaterThan(0);
  const wide = await snapshotPixels(page);
  expect(compareImages(narrow, wide, 8).differingFraction).toBeGreaterThan(0.1);
});

test('? lists the keyboard shortcuts, and Escape hides them', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=2000');
  const help = page.locator('.shortcut-help');
  await expect(help).toBeHidden();
  await page.keyboard.press('?');
  await expect(help).toBeVisible();
  await expect(help).toContainText('Enhanced Gooch');
  await expect(help.locator('dt', { hasText: /^L$/ })).toHaveCount(1);
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
});

test('back and forward step through models and modes; links carry a version', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=2000&mode=toon');
  await page.evaluate(() => window.shading.set({ mode: 'gooch' }));
  await page.waitForFunction(() => window.location.search.includes('mode=gooch'));
  await page.evaluate(() => window.shading.set({ lambdaSharp: 3 })); // a parameter: same entry
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-gooch' }));
  await page.waitForFunction(() => window.location.search.includes('mode=enhanced-gooch'));
  expect(page.url()).toContain('v=2');
  await page.goBack();
  await page.waitForFunction(() => window.shading.get().mode === 'gooch');
  expect(await page.evaluate(() => window.shading.get().lambdaSharp)).toBe(3);
  await page.goBack();
  await page.waitForFunction(() => window.shading.get().mode === 'toon');
  await page.goForward();
  await page.waitForFunction(() => window.shading.get().mode === 'gooch');
});

test('a link from a newer version still opens, with a warning', async ({ page }) => {
  const log = await openApp(page, 'v=99&mode=toon&futureSetting=1');
  expect(await page.evaluate(() => window.shading.get().mode)).toBe('toon');
  expect(log.warnings.some((w) => w.includes('v=99'))).toBe(true);
  expect(log.errors).toEqual([]);
});

test('"copy link" puts a link on the clipboard that reproduces the view', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page, 'model=torus&tessellation=10000&mode=enhanced-toon&cameraAzimuth=40');
  await page.locator('.lil-gui button', { hasText: 'copy link' }).click();
  await expect(page.locator('.status-notice')).toContainText('Link copied');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  const settings = await page.evaluate(() => window.shading.get());
  const picture = await snapshotPixels(page);
  await page.goto('about:blank');
  await openApp(page, new URL(link).search.slice(1));
  expect(await page.evaluate(() => window.shading.get())).toEqual(settings);
  expect(compareImages(picture, await snapshotPixels(page), 2).differingFraction).toBeLessThan(0.001);
});
