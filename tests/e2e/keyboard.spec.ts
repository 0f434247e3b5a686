/**
 * Keyboard alone (issue 26, WCAG 2.1.1): Tab reaches the view first and then follows the
 * layout, the focus is visible, and the main tasks (mode, orbit, zoom, light, probe,
 * compare, export) are done with keys only; each step is checked by what a user notices:
 * the settings, the picture, the probe's text, a saved file.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages, type Pixels } from './support/appPage.ts';

const QUERY = 'model=bunny';

/** What has the focus: the canvas, a button's or title's text, a control's name. */
const focused = (page: Page) =>
  page.evaluate(() => {
    const element = document.activeElement as HTMLElement | null;
    if (!element || element === document.body) return 'body';
    if (element.id === 'viewport') return 'canvas';
    const controller = element.closest('.lil-controller');
    if (controller && !element.classList.contains('lil-title'))
      return `control: ${controller.querySelector('.lil-name')?.textContent ?? ''}`;
    return (element.getAttribute('aria-label') ?? element.textContent ?? '').trim();
  });

/** Presses Tab until `wanted` has the focus (at most `limit` presses): the keyboard path to it. */
async function tabTo(page: Page, wanted: string, limit = 80): Promise<number> {
  for (let presses = 1; presses <= limit; presses++) {
    await page.keyboard.press('Tab');
    if ((await focused(page)) === wanted) return presses;
  }
  throw new Error(`Tab never reached "${wanted}"`);
}

/** Share of pixels that differ by more than 8 levels. */
const changed = (a: Pixels, b: Pixels) => compareImages(a, b, 8).differingFraction;

async function pressAndDraw(page: Page, key: string): Promise<Pixels> {
  await page.keyboard.press(key);
  return snapshotPixels(page);
}

test('Tab: the view first, then the overlays top left, then the panel; the focus outline shows on each', async ({ page }) => {
  await openApp(page, QUERY);
  const order: string[] = [];
  for (let i = 0; i < 4; i++) {
    await page.keyboard.press('Tab');
    order.push(await focused(page));
    const outline = await page.evaluate(() => {
      const style = getComputedStyle(document.activeElement!);
      return { style: style.outlineStyle, width: parseFloat(style.outlineWidth) };
    });
    expect(outline.style, order.at(-1)).toBe('solid');
    expect(outline.width, order.at(-1)).toBeGreaterThanOrEqual(2);
  }
  expect(order).toEqual(['canvas', 'Equations', 'Geometry-based shading', 'control: mode']);
  // the panel's select is see-through: its display carries the outline
  const display = await page.evaluate(
    () => getComputedStyle(document.activeElement!.closest('.lil-widget')!.querySelector('.lil-display')!).outlineStyle,
  );
  expect(display).toBe('solid');
});

test('keyboard alone: mode, orbit, zoom, light, probe, compare and export', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page, QUERY);
  expect(await tabTo(page, 'canvas')).toBe(1);
  const canvas = page.locator('#viewport');
  const description = page.locator('#view-description');
  let picture = await snapshotPixels(page);

  // mode
  let next = await pressAndDraw(page, '5');
  expect((await page.evaluate(() => window.shading.get())).mode).toBe('enhanced-gooch');
  expect(changed(picture, next), 'Gooch looks different').toBeGreaterThan(0.05);
  await expect(canvas).toHaveAttribute('aria-label', '3D view of bunny, Enhanced Gooch');
  await expect(description).toContainText('warm colour where the surface faces the light');
  picture = next;

  // orbit: left and up
  const before = await page.evaluate(() => window.shading.get());
  await page.keyboard.press('ArrowLeft');
  next = await pressAndDraw(page, 'ArrowUp');
  let after = await page.evaluate(() => window.shading.get());
  expect(after.cameraAzimuth).toBeCloseTo(before.cameraAzimuth + 5, 6);
  expect(after.cameraElevation).toBeCloseTo(before.cameraElevation + 5, 6);
  expect(changed(picture, next), 'the bunny is seen from elsewhere').toBeGreaterThan(0.01);
  await expect(description).toContainText(`azimuth ${Math.round(after.cameraAzimuth)}°, elevation ${Math.round(after.cameraElevation)}°`);
  await page.waitForFunction(() => window.location.search.includes('cameraAzimuth='));
  picture = next;

  // zoom in: the model covers more of the view
  const background = (p: Pixels) => {
    let covered = 0;
    for (let i = 0; i < p.data.length; i += 4) if (Math.abs(p.data[i] - p.data[0]) + Math.abs(p.data[i + 1] - p.data[1]) > 6) covered++;
    return covered / (p.width * p.height);
  };
  await page.keyboard.press('+');
  next = await pressAndDraw(page, '+');
  after = await page.evaluate(() => window.shading.get());
  expect(after.cameraDistance).toBeCloseTo(before.cameraDistance / 1.21, 3);
  expect(background(next), 'closer: larger on screen').toBeGreaterThan(1.15 * background(picture));
  next = await pressAndDraw(page, '-');
  expect((await page.evaluate(() => window.shading.get())).cameraDistance).toBeCloseTo(before.cameraDistance / 1.1, 3);
  picture = next;

  // light
  for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowRight');
  next = await pressAndDraw(page, 'Shift+ArrowRight');
  after = await page.evaluate(() => window.shading.get());
  expect(after.lightAzimuth).toBe(before.lightAzimuth + 20);
  expect(after.cameraAzimuth, 'the camera stays').toBeCloseTo(before.cameraAzimuth + 5, 6);
  expect(changed(picture, next), 'the light moved').toBeGreaterThan(0.01);

  // probe: P at the centre, Ctrl+arrows move it
  const probe = page.locator('.pixel-probe');
  const settledProbe = page.locator('.pixel-probe:not([data-reading])');
  await expect(probe).toBeHidden();
  await page.keyboard.press('p');
  await expect(settledProbe).toBeVisible();
  await expect(probe).toContainText('n (view space)');
  const marker = page.locator('.pixel-probe__marker');
  const box = await canvas.boundingBox();
  const centre = await marker.boundingBox();
  expect(centre!.x + centre!.width / 2).toBeCloseTo(box!.x + box!.width / 2, 0);
  const normalAtCentre = await probe.locator('dt', { hasText: 'n (view space)' }).locator('+ dd').textContent();
  for (let i = 0; i < 4; i++) await page.keyboard.press('Control+ArrowRight');
  await expect(settledProbe).toBeVisible();
  const moved = await marker.boundingBox();
  expect(moved!.x - centre!.x).toBeCloseTo(40, 0);
  await expect(probe.locator('dt', { hasText: 'n (view space)' }).locator('+ dd')).not.toHaveText(normalAtCentre!);
  await page.keyboard.press('Escape');
  await expect(probe).toBeHidden();

  // compare: Tab into the panel's Compare folder, open it, choose split by typing
  await tabTo(page, 'Compare');
  await page.keyboard.press('Enter');
  await tabTo(page, 'control: compare');
  picture = await snapshotPixels(page);
  await page.keyboard.press('s');
  await page.waitForFunction(() => window.shading.get().compare === 'split');
  next = await snapshotPixels(page);
  expect(changed(picture, next), 'the left half shows plain Gooch').toBeGreaterThan(0.01);
  await expect(page.locator('.compare-label--left')).toHaveText('Gooch');
  await expect(page.locator('.compare-divider')).toBeVisible();
  await expect(canvas).toHaveAttribute('aria-label', /split comparison/);

  // export: the Export folder's "save PNG" saves a file
  await tabTo(page, 'Export');
  await page.keyboard.press('Enter');
  await tabTo(page, 'control: save PNG');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Enter');
  expect((await download).suggestedFilename()).toMatch(/\.png$/);
  await expect(page.locator('.status-notice')).toContainText('Saved');
});

test('the split divider moves with the arrow keys and says where it is', async ({ page }) => {
  await openApp(page, `${QUERY}&compare=split`);
  const divider = page.locator('.compare-divider');
  await tabTo(page, 'divider between the two sides; left and right arrows move it');
  await expect(divider).toHaveAttribute('aria-valuenow', '50');
  await page.keyboard.press('ArrowRight');
  await expect(divider).toHaveAttribute('aria-valuenow', '52');
  expect((await page.evaluate(() => window.shading.get())).splitPosition).toBeCloseTo(0.52, 6);
});

test('a folder whose opening transition never ends (no transitionend) still ends open, at its height, and clickable', async ({ page }) => {
  await openApp(page, QUERY);
  // the failure CI met once: no frame between the start and the target height, so no transition to end
  await page.addStyleTag({ content: '.lil-gui.lil-transition > .lil-children { transition-property: none !important; }' });
  const folder = page.locator('.lil-gui:not(.lil-root)', {
    has: page.locator(':scope > .lil-title', { hasText: /^Light & view$/ }),
  });
  await folder.locator(':scope > .lil-title').click();
  await expect
    .poll(() => folder.locator(':scope > .lil-children').evaluate((e) => (e as HTMLElement).style.height), { timeout: 5000 })
    .toBe('');
  await expect(folder).not.toHaveClass(/lil-closed|lil-transition/);
  const children = folder.locator(':scope > .lil-children');
  expect(await children.evaluate((e) => getComputedStyle(e).pointerEvents)).toBe('auto');
});

test('reduced motion: the panel folders open without an animation, and end open', async ({ browser, baseURL }) => {
  for (const reducedMotion of ['no-preference', 'reduce'] as const) {
    const context = await browser.newContext({ reducedMotion, baseURL, viewport: { width: 800, height: 600 } });
    const page = await context.newPage();
    await openApp(page, QUERY);
    const folder = page.locator('.lil-gui:not(.lil-root)', {
      has: page.locator(':scope > .lil-title', { hasText: /^Light & view$/ }),
    });
    const duration = await folder.evaluate((element) => {
      element.classList.add('lil-transition');
      const seconds = parseFloat(getComputedStyle(element.querySelector('.lil-children')!).transitionDuration);
      element.classList.remove('lil-transition');
      return seconds;
    });
    if (reducedMotion === 'reduce') expect(duration).toBeLessThan(0.001);
    else expect(duration).toBeGreaterThan(0.1);
    // opened by lil-gui's own animation code: it must end open, at its natural height
    await folder.locator(':scope > .lil-title').click();
    await expect(folder).not.toHaveClass(/lil-closed|lil-transition/);
    await expect
      .poll(() => folder.locator(':scope > .lil-children').evaluate((e) => (e as HTMLElement).style.height), { timeout: 5000 })
      .toBe('');
    await expect(folder.locator('.lil-controller', { hasText: 'camera azimuth' })).toBeVisible();
    await context.close();
  }
});
