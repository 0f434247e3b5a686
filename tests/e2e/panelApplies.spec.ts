/**
 * The panel shows only what acts on the current model, mode and estimator (the rules are
 * in src/settings/applicability.ts, checked against the shaders in tests/unit). Here: the
 * panel's DOM as a user sees it, while the URL and the API keep accepting every key.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, expectCleanConsole } from './support/appPage.ts';
import { dropFile, writeObj } from './support/badInputCorpus.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';

const control = (page: Page, label: string) =>
  page.locator('.lil-controller').filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${label}$`) }) });
const folder = (page: Page, title: string) =>
  page.locator('.lil-gui:not(.lil-root)', { has: page.locator(':scope > .lil-title', { hasText: new RegExp(`^${title}`) }) });

test('tessellation shows for a generated shape only: not for the bunny, not for a loaded file', async ({ page }) => {
  const log = await openApp(page, 'model=bunny');
  await expect(control(page, 'model')).toBeVisible();
  await expect(control(page, 'tessellation \\(triangles\\)')).toBeHidden();
  await control(page, 'model').locator('select').selectOption('torus');
  await page.evaluate(() => window.shading.ready());
  await expect(control(page, 'tessellation \\(triangles\\)')).toBeVisible();
  await dropFile(page, { name: 'scan.obj', bytes: new TextEncoder().encode(writeObj(createSphere(1, 2))) });
  await expect(control(page, 'tessellation \\(triangles\\)')).toBeHidden();
  // the API still sets it (it acts again once the torus is shown)
  await page.evaluate(() => window.shading.set({ tessellation: 3000 }));
  expect(await page.evaluate(() => window.shading.get().tessellation)).toBe(3000);
  expectCleanConsole(log);
});

test('hessian foreshortening shows with the hessian estimator only; a linked lambda disables lambda curvature', async ({ page }) => {
  const log = await openApp(page, 'mode=enhanced-blinn-phong&hessianForeshortening=0.4');
  // accepted from the URL although it does not act yet
  expect(await page.evaluate(() => window.shading.get().hessianForeshortening)).toBe(0.4);
  const foreshortening = control(page, 'hessian foreshortening f');
  await expect(foreshortening).toBeHidden();
  await control(page, 'curvature method').locator('select').selectOption('hessian');
  await expect(foreshortening).toBeVisible();
  await expect(foreshortening.locator('input').first()).toHaveValue('0.4');
  await control(page, 'curvature method').locator('select').selectOption('vertex');
  await expect(foreshortening).toBeHidden();

  const lambdaCurv = control(page, 'lambda curvature');
  await expect(lambdaCurv).not.toHaveClass(/lil-disabled/);
  await control(page, 'one lambda for both').locator('input').check();
  await expect(lambdaCurv).toHaveClass(/lil-disabled/);
  expectCleanConsole(log);
});

test('each style shows its own folder; a plain view of normals hides the enhancement and the light', async ({ page }) => {
  const log = await openApp(page, 'mode=toon');
  await expect(folder(page, 'Toon')).toBeVisible();
  await expect(folder(page, 'Gooch')).toBeHidden();
  await expect(folder(page, 'Enhancement')).toBeHidden(); // plain toon: no n', no G
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-gooch' }));
  await expect(folder(page, 'Gooch')).toBeVisible();
  await expect(folder(page, 'Toon')).toBeHidden();
  await expect(folder(page, 'Enhancement')).toBeVisible();
  await expect(control(page, 'curvature view range')).toBeHidden();
  await page.evaluate(() => window.shading.set({ mode: 'normal' }));
  await expect(folder(page, 'Enhancement')).toBeHidden();
  await expect(folder(page, 'Blinn-Phong')).toBeHidden();
  await expect(control(page, 'light azimuth')).toBeHidden();
  await expect(control(page, 'camera azimuth')).toBeAttached();
  await expect(folder(page, 'Light & view')).toBeVisible();
  expectCleanConsole(log);
});

test("comparing shows the comparison's controls, and the edited side decides the shading ones", async ({ page }) => {
  const log = await openApp(page, 'mode=enhanced-toon');
  await folder(page, 'Compare').locator(':scope > .lil-title').click(); // the folder starts closed
  await expect(control(page, 'compare')).toBeVisible();
  await expect(control(page, 'divider')).toBeHidden();
  await expect(control(page, 'edit side')).toBeHidden();
  await expect(control(page, 'left side')).toBeHidden();
  await page.evaluate(() => window.shading.set({ compare: 'split', compareLeftMode: 'gooch' }));
  await expect(control(page, 'edit side')).toBeVisible();
  await expect(control(page, 'left side')).toBeVisible();
  await expect(control(page, 'divider')).toBeVisible();
  await expect(control(page, 'difference gain')).toBeHidden();
  await expect(folder(page, 'Toon')).toBeVisible();
  await expect(folder(page, 'Gooch')).toBeHidden();
  await control(page, 'edit side').locator('select').selectOption('left');
  await expect(folder(page, 'Gooch')).toBeVisible();
  await expect(folder(page, 'Toon')).toBeHidden();
  expectCleanConsole(log);
});
