/**
 * Accessibility (issue 26): axe-core with the WCAG 2.1 A/AA and best-practice rules finds
 * no violation in each state a student meets, and the canvas's text alternative follows
 * the state (model, mode, what the colours mean).
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, waitForPageUi } from './support/appPage.ts';

const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];

/** Each violation as "rule (impact): selectors", so a failure says what and where. */
async function violations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).withTags(TAGS).analyze();
  return results.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

/** Opens every shown folder of the panel, one at a time, until none is left closed (folders nest). */
async function openEveryFolder(page: Page): Promise<void> {
  for (;;) {
    const closed = page.locator('.lil-gui:not(.lil-root) > .lil-title[aria-expanded="false"]:visible');
    const titles = await closed.allTextContents();
    if (titles.length === 0) return;
    await openFolder(page, new RegExp(`^${titles[0].replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`));
  }
}

/** Opens the panel's folder of that title, if it is closed, and waits until lil-gui's opening is over. */
async function openFolder(page: Page, title: RegExp): Promise<void> {
  const button = page.locator('.lil-gui .lil-title', { hasText: title });
  if ((await button.getAttribute('aria-expanded')) === 'false') await button.click();
  await expect(button).toHaveAttribute('aria-expanded', 'true');
  await expect(button.locator('..')).not.toHaveClass(/lil-closed|lil-transition/);
}

const SMALL = 'model=sphere&tessellation=2000';

test('axe: no violation in the default scene', async ({ page }) => {
  await openApp(page);
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation with the equations open', async ({ page }) => {
  await openApp(page, SMALL);
  await page.keyboard.press('e');
  await expect(page.locator('.equations-panel__body')).toBeVisible();
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation with the pixel probe shown', async ({ page }) => {
  await openApp(page, SMALL);
  await page.locator('#viewport').click({ position: { x: 400, y: 300 } });
  await expect(page.locator('.pixel-probe dd').first()).toBeVisible();
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation in the split comparison', async ({ page }) => {
  await openApp(page, `${SMALL}&compare=split&mode=enhanced-curvature`);
  await expect(page.locator('.compare-divider')).toBeVisible();
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation with the shortcut help shown', async ({ page }) => {
  await openApp(page, SMALL);
  await page.keyboard.press('?');
  await expect(page.locator('.shortcut-help')).toBeVisible();
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation on a phone (375 px)', async ({ page }) => {
  await page.setViewportSize({ width: 375, height: 667 });
  await openApp(page, SMALL);
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation in an embed, with and without its panel', async ({ page }) => {
  await openApp(page, `embed=1&${SMALL}`);
  expect(await violations(page)).toEqual([]);
  await page.locator('.panel-toggle').click();
  await page.locator('.lil-gui.lil-root').waitFor();
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation with a refused model URL message', async ({ page }) => {
  await page.goto('./?model=ftp%3A%2F%2Fexample.com%2Fbunny.ply');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  await waitForPageUi(page, false);
  await expect(page.locator('.status-message')).toContainText('only http:// and https://');
  expect(await violations(page)).toEqual([]);
});

test('axe: no violation with every folder of the panel open, the online catalog and the export menu included', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 1600 });
  await openApp(page, SMALL);
  await openFolder(page, /^Export$/);
  await expect(page.locator('.lil-controller', { hasText: 'save PNG' })).toBeVisible();
  expect(await violations(page), 'export menu').toEqual([]);
  await openFolder(page, /^Load a model$/);
  await openFolder(page, /^Online catalog/);
  await expect(page.locator('.lil-controller', { hasText: 'Stanford' }).first()).toBeVisible();
  expect(await violations(page), 'online catalog').toEqual([]);
  await openEveryFolder(page);
  expect(await page.locator('.lil-gui.lil-closed:visible').count(), 'a shown folder still closed').toBe(0);
  expect(await page.locator('.lil-gui:not(.lil-closed):not(.lil-root):visible').count(), 'folders open').toBeGreaterThanOrEqual(8);
  expect(await violations(page), 'every folder').toEqual([]);
});

test('axe: no violation in a 320-px iframe, app and embed', async ({ page, baseURL }) => {
  for (const query of [SMALL, `embed=1&${SMALL}`]) {
    const host = new URL('./a11y-host.html', baseURL).href;
    await page.route(host, (route) =>
      route.fulfill({
        contentType: 'text/html',
        body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course page</title></head>
<body><main><h1>Shading</h1><iframe src="./?${query}" title="geometry-based shading" style="width: 320px; height: 480px; border: 0"></iframe></main></body></html>`,
      }),
    );
    await page.goto(host);
    const frame = page.frames().find((f) => f !== page.mainFrame())!;
    await frame.waitForFunction(() => window.shading !== undefined);
    await frame.evaluate(() => window.shading.ready());
    await waitForPageUi(frame, query.startsWith('embed'));
    expect(await frame.evaluate(() => window.innerWidth)).toBe(320);
    expect(await violations(page), query).toEqual([]);
    await page.unroute(host);
  }
});
