/**
 * Offline after the first visit (issue 26, docs/publishing.md "Offline"): the built app,
 * served from a subfolder by a plain static server that lets the browser keep nothing in
 * its HTTP cache (no-store), so that with the network off only the service worker can
 * answer. A first visit installs it; a reload with the network off then draws the default
 * scene, each built-in model, compressed glTF and an embed as online. `?model=<url>`
 * downloads still go to the network and the app's own model cache. Two builds served in
 * turn: the open page says a new one is there, and a reload takes it; a host that serves no
 * sw.js any more (a build from before it) gets its pages back.
 */
import { execFile } from 'node:child_process';
import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import type { BrowserContext, Frame, Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { serveBuiltApp, type StaticServer } from './support/staticServer.ts';
import { compareImages, expectCleanConsole, snapshotPixels, waitForPageUi, type ConsoleLog, type Pixels } from './support/appPage.ts';
import { dropFile, writeObj } from './support/badInputCorpus.ts';
import { writeDracoGlb, writeMeshoptGlb } from './support/compressedGltf.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { MODEL_IDS } from '../../src/settings/Settings.ts';

const UNDER = '/courses/shading/';
const noStore = (path: string): Record<string, string> => ({
  'cache-control': 'no-store',
  ...(path.endsWith('.html') ? { 'content-security-policy': "frame-ancestors 'self'" } : {}),
});

let host: StaticServer;
test.beforeAll(async () => {
  host = await serveBuiltApp(0, { under: UNDER, headers: noStore });
});
test.afterAll(() => host.close());

/**
 * What reached the server since the n-th request, but the browser's own update checks of
 * sw.js: Chromium's emulated offline does not cover those (a real one does); it does cover
 * the page's, its Workers' and the service worker's fetches.
 */
const appRequestsSince = (n: number) => host.requests.slice(n).filter((r) => !r.path.endsWith('/sw.js'));

/** Opens the app (or a frame of it) and waits until the offline copy is in charge: installed (precached) and controlling. */
async function openOnline(page: Page, query = ''): Promise<void> {
  await page.goto(`${host.origin}${UNDER}${query}`);
  await waitForApp(page);
  await waitForOfflineCopy(page);
}

async function waitForApp(target: Page | Frame): Promise<void> {
  await target.waitForFunction(() => window.shading !== undefined);
  await target.evaluate(() => window.shading.ready());
}

async function waitForOfflineCopy(target: Page | Frame): Promise<void> {
  await target.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated', null, { timeout: 60_000 });
}

async function reloadOffline(page: Page, context: BrowserContext): Promise<void> {
  await context.setOffline(true);
  await page.reload();
  await waitForApp(page);
}

/** The centre pixel, whether it is the background, and the spread of luminance in the 41 x 41 pixels around it (shading, not a flat fill). */
function centre(pixels: Pixels, background: string): { isBackground: boolean; luminanceSpread: number } {
  const bg = [1, 3, 5].map((i) => parseInt(background.slice(i, i + 2), 16));
  const [cx, cy] = [Math.floor(pixels.width / 2), Math.floor(pixels.height / 2)];
  const at = (x: number, y: number) => [0, 1, 2].map((c) => pixels.data[4 * (y * pixels.width + x) + c]);
  const middle = at(cx, cy);
  const luminances: number[] = [];
  for (let y = cy - 20; y <= cy + 20; y++)
    for (let x = cx - 20; x <= cx + 20; x++) luminances.push(at(x, y).reduce((s, v) => s + v, 0) / 3);
  return {
    isBackground: middle.every((v, c) => Math.abs(v - bg[c]) <= 2),
    luminanceSpread: Math.max(...luminances) - Math.min(...luminances),
  };
}

/** Share of the view that is not the background colour. */
function coverage(pixels: Pixels, background: string): number {
  const bg = [1, 3, 5].map((i) => parseInt(background.slice(i, i + 2), 16));
  let covered = 0;
  for (let i = 0; i < pixels.data.length; i += 4) if ([0, 1, 2].some((c) => Math.abs(pixels.data[i + c] - bg[c]) > 2)) covered++;
  return covered / (pixels.width * pixels.height);
}

const viewOf = async (target: Page | Frame) => ({
  pixels: await snapshotPixels(target as Page),
  background: (await target.evaluate(() => window.shading.get())).background,
});

test('a reload with the network off draws the default scene as online, its UI and all from the offline copy', async ({ page, context }) => {
  const log: ConsoleLog = { errors: [], warnings: [] };
  page.on('pageerror', (error) => log.errors.push(`uncaught: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') log.errors.push(message.text());
    if (message.type() === 'warning') log.warnings.push(message.text());
  });
  await openOnline(page);
  const online = await viewOf(page);
  const requestsOnline = host.requests.length;
  await reloadOffline(page, context);
  await waitForPageUi(page, false); // the panel's lazy chunks came from the offline copy too
  const offline = await viewOf(page);
  const facts = centre(offline.pixels, offline.background);
  expect(facts.isBackground, 'the model is drawn in the middle of the view').toBe(false);
  expect(facts.luminanceSpread, 'and shaded, not a flat fill').toBeGreaterThan(20);
  expect(compareImages(online.pixels, offline.pixels, 2).differingFraction, 'the same picture as online').toBeLessThan(0.001);
  expect(appRequestsSince(requestsOnline), 'nothing but update checks reached the server').toEqual([]);
  await expect(page.locator('.status-message')).toHaveCount(0);
  expectCleanConsole(log);
});

test('each built-in model draws offline as online', async ({ page, context }) => {
  test.setTimeout(180_000);
  await openOnline(page);
  const online = new Map<string, Pixels>();
  for (const model of MODEL_IDS) {
    await page.evaluate((id) => window.shading.set({ model: id }), model);
    await page.evaluate(() => window.shading.ready());
    online.set(model, await snapshotPixels(page));
  }
  const requestsOnline = host.requests.length;
  await reloadOffline(page, context);
  for (const model of MODEL_IDS) {
    await page.evaluate((id) => window.shading.set({ model: id }), model);
    await page.evaluate(() => window.shading.ready());
    const offline = await viewOf(page);
    expect(await page.evaluate(() => window.shading.get().model)).toBe(model);
    expect(coverage(offline.pixels, offline.background), `${model}: drawn`).toBeGreaterThan(0.05);
    expect(compareImages(online.get(model)!, offline.pixels, 2).differingFraction, `${model}: as online`).toBeLessThan(0.001);
  }
  expect(appRequestsSince(requestsOnline)).toEqual([]);
  await expect(page.locator('.status-message')).toHaveCount(0);
});

test('offline, Draco and meshopt GLB files still decode: both decoders are in the offline copy', async ({ page, context }) => {
  const sphere = createSphere(1, 4);
  const [draco, meshopt] = await Promise.all([writeDracoGlb(sphere, 16), writeMeshoptGlb(sphere)]);
  await openOnline(page);
  const requestsOnline = host.requests.length;
  await reloadOffline(page, context);
  await waitForPageUi(page, false);
  await dropFile(page, { name: 'sphere-draco.glb', bytes: draco.bytes });
  await expect(page.locator('.model-status')).toContainText('Showing sphere-draco.glb: GLB, 5,120 triangles');
  await dropFile(page, { name: 'sphere-meshopt.glb', bytes: meshopt.bytes });
  await expect(page.locator('.model-status')).toContainText('Showing sphere-meshopt.glb: GLB, 5,120 triangles');
  await expect(page.locator('.status-message')).toHaveCount(0);
  expect(appRequestsSince(requestsOnline)).toEqual([]);
});

test('an embed on a course page of the same site draws offline after the first visit', async ({ page, context }) => {
  // A course page on the app's site, outside its folder (not the app's, nor its service
  // worker's): the test answers for it, online or not. An embed on another site has an
  // offline copy only where the browser lets third-party frames keep storage (docs/publishing.md).
  const course = `${host.origin}/lessons/lesson.html`;
  await context.route(course, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><title>Lesson</title><iframe id="figure" src="${host.origin}${UNDER}index.html?embed=1" width="640" height="480"></iframe>`,
    }),
  );
  const frame = async () => {
    await page.locator('#figure').waitFor();
    return (await page.locator('#figure').elementHandle())!.contentFrame().then((f) => f!);
  };
  await page.goto(course);
  let embed = await frame();
  await waitForApp(embed);
  await waitForOfflineCopy(embed);
  const online = await viewOf(embed);
  await context.setOffline(true);
  await page.reload();
  embed = await frame();
  await waitForApp(embed);
  await expect(embed.locator('#app')).toHaveClass(/embedded/);
  const offline = await viewOf(embed);
  expect(centre(offline.pixels, offline.background).isBackground).toBe(false);
  expect(compareImages(online.pixels, offline.pixels, 2).differingFraction).toBeLessThan(0.001);
});

test('?model=<url> downloads still go to the network and the model cache, not into the offline copy', async ({ page, context }) => {
  const folder = await mkdtemp(join(tmpdir(), 'shading-model-'));
  await writeFile(join(folder, 'sphere.obj'), writeObj(createSphere(1, 3)));
  const models = await serveBuiltApp(0, {
    root: () => folder,
    headers: () => ({ 'access-control-allow-origin': '*', 'cache-control': 'no-store' }),
  });
  try {
    const url = `${models.origin}/sphere.obj`;
    const query = `?model=${encodeURIComponent(url)}`;
    const downloads = () => models.requests.filter((r) => r.path === '/sphere.obj').length;
    await openOnline(page, query);
    await expect(page.locator('.model-status')).toContainText('Showing sphere.obj');
    expect(downloads()).toBe(1);
    const caches = () =>
      page.evaluate(async (href) => {
        const names = await window.caches.keys();
        const holding = [];
        for (const name of names) if (await (await window.caches.open(name)).match(href)) holding.push(name);
        return holding;
      }, url);
    expect(await caches(), 'the model is in the model cache only').toEqual(['geometry-shading-models-v1']);
    // with the service worker in charge, a model not in the model cache is downloaded again
    await page.evaluate(() => window.caches.delete('geometry-shading-models-v1'));
    await page.reload();
    await waitForApp(page);
    await expect(page.locator('.model-status')).toContainText('Showing sphere.obj');
    expect(downloads(), 'downloaded again: the service worker did not answer it').toBe(2);
    const online = await viewOf(page);
    // and offline it comes from the model cache, as without a service worker
    await reloadOffline(page, context);
    await expect(page.locator('.model-status')).toContainText('Showing sphere.obj');
    expect(downloads()).toBe(2);
    const offline = await viewOf(page);
    expect(compareImages(online.pixels, offline.pixels, 2).differingFraction).toBeLessThan(0.001);
  } finally {
    await models.close();
    await rm(folder, { recursive: true });
  }
});

test.describe('a new deploy', () => {
  const builds = { a: '', b: '', before: '' };
  let root = '';
  let deploy: StaticServer;
  let served = '';
  const buildOf = async (folder: string) =>
    /<meta name="shading-build" content="([0-9a-f]+)"/.exec(await readFile(join(folder, 'index.html'), 'utf8'))![1];

  test.beforeAll(async () => {
    test.setTimeout(180_000);
    root = await mkdtemp(join(tmpdir(), 'shading-deploys-'));
    // two real builds of this tree: the second for another site address, so its index.html differs
    const build = (outDir: string, env: Record<string, string>) =>
      promisify(execFile)('node_modules/.bin/vite', ['build', '--outDir', outDir, '--emptyOutDir'], { env: { ...process.env, ...env } });
    builds.a = join(root, 'a');
    builds.b = join(root, 'b');
    await build(builds.a, {});
    await build(builds.b, { SITE_URL: 'https://example.edu/courses/shading/' });
    // as the builds before the offline copy were: A without sw.js and its stamp
    builds.before = join(root, 'before');
    await cp(builds.a, builds.before, { recursive: true });
    await rm(join(builds.before, 'sw.js'));
    const page = join(builds.before, 'index.html');
    await writeFile(page, (await readFile(page, 'utf8')).replace(/\s*<meta name="shading-build"[^>]*>/, ''));
    served = builds.a;
    deploy = await serveBuiltApp(0, { under: UNDER, headers: noStore, root: () => served });
  });
  test.afterAll(async () => {
    await deploy?.close();
    if (root) await rm(root, { recursive: true });
  });

  test('the open page says a new version is there, a reload takes it; so are a rollback and a build without sw.js', async ({
    page,
    context,
  }) => {
    const [a, b] = [await buildOf(builds.a), await buildOf(builds.b)];
    expect(a).not.toBe(b);
    const shownBuild = () => page.evaluate(() => document.querySelector<HTMLMetaElement>('meta[name="shading-build"]')!.content);
    const notice = page.locator('.status-notice', { hasText: 'A new version of this app' });
    await page.goto(`${deploy.origin}${UNDER}`);
    await waitForApp(page);
    await waitForOfflineCopy(page);
    expect(await shownBuild()).toBe(a);
    await expect(notice).toHaveCount(0);

    // B is deployed while the page is open: it looks again when its tab is shown
    served = builds.b;
    await page.evaluate(() => document.dispatchEvent(new Event('visibilitychange')));
    await expect(notice).toBeVisible({ timeout: 60_000 });
    expect(await shownBuild(), 'the page itself is still A').toBe(a);
    await page.reload();
    await waitForApp(page);
    expect(await shownBuild(), 'the reload shows B').toBe(b);
    expect(await page.locator('link[rel="canonical"]').getAttribute('href')).toBe('https://example.edu/courses/shading/');
    await expect(notice).toHaveCount(0);

    // A again (a rollback), found by a reload alone: that reload shows A, if the browser's
    // check had found it already, or still B (its offline copy) saying so; the next one shows A
    served = builds.a;
    await page.reload();
    await waitForApp(page);
    if ((await shownBuild()) === b) {
      await expect(notice).toBeVisible({ timeout: 60_000 });
      await page.reload();
      await waitForApp(page);
    }
    expect(await shownBuild()).toBe(a);
    await expect(notice).toHaveCount(0);
    await expect(page.locator('.status-message')).toHaveCount(0);
    // and the rolled-back build is the offline copy now
    await waitForOfflineCopy(page);
    await reloadOffline(page, context);
    expect(await shownBuild()).toBe(a);
    await context.setOffline(false);

    // a build from before the offline copy (no sw.js, no build stamp): the copy steps aside
    served = builds.before;
    await page.evaluate(() => document.dispatchEvent(new Event('visibilitychange')));
    await expect(notice).toBeVisible({ timeout: 60_000 });
    await page.reload();
    await waitForApp(page);
    expect(await page.locator('meta[name="shading-build"]').count(), "the host's build").toBe(0);
    expect(await page.evaluate(() => navigator.serviceWorker.controller)).toBeNull();
    expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistration()) ?? null)).toBeNull();
  });
});
