/**
 * Publishing (docs/publishing.md): the built dist/ copied to any static host, in any
 * subfolder. Here dist/ is served from /courses/shading/ by a plain node:http file server
 * (not Vite) that sends the headers the guide recommends; the app, a permalink and an embed
 * load from there and draw what they draw on the test server's root.
 */
import { test, expect } from './support/test.ts';
import { PNG } from 'pngjs';
import { serveBuiltApp, type StaticServer } from './support/staticServer.ts';
import { compareImages, expectCleanConsole, openApp, snapshotPixels, type Pixels } from './support/appPage.ts';
import { dropFile } from './support/badInputCorpus.ts';
import { writeDracoGlb } from './support/compressedGltf.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';

const UNDER = '/courses/shading/';
let host: StaticServer;

/** The headers docs/publishing.md asks a host to send. */
function publishingHeaders(path: string): Record<string, string> {
  if (path.startsWith('assets/')) return { 'cache-control': 'public, max-age=31536000, immutable' };
  if (path.endsWith('.html')) return { 'cache-control': 'no-cache', 'content-security-policy': "frame-ancestors 'self'" };
  return { 'cache-control': 'no-cache' };
}

test.beforeAll(async () => {
  host = await serveBuiltApp(0, { under: UNDER, headers: publishingHeaders });
});
test.afterAll(() => host.close());

/** Share of pixels that are not the background colour, and whether the corners are background. */
function coverage(pixels: Pixels, background: string): { covered: number; cornersAreBackground: boolean } {
  const bg = [1, 3, 5].map((i) => parseInt(background.slice(i, i + 2), 16));
  const isBackground = (i: number) => Math.max(...bg.map((c, k) => Math.abs(pixels.data[i + k] - c))) <= 2;
  let covered = 0;
  for (let i = 0; i < pixels.data.length; i += 4) if (!isBackground(i)) covered++;
  const w = pixels.width,
    h = pixels.height;
  const corners = [0, w - 1, (h - 1) * w, h * w - 1].every((p) => isBackground(4 * p));
  return { covered: covered / (w * h), cornersAreBackground: corners };
}

function decode(dataUrl: string): Pixels {
  const png = PNG.sync.read(Buffer.from(dataUrl.split(',')[1], 'base64'));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

function requestsOutside(): string[] {
  return host.requests.filter((r) => !r.path.startsWith(UNDER) || r.status !== 200).map((r) => `${r.status} ${r.path}`);
}

test('the app loads from a subfolder of a plain static server: every file from there, the model drawn', async ({ page }) => {
  const log = await openApp(page); // at the test server's root first, for the picture to match
  const atRoot = await snapshotPixels(page);
  await page.goto(`${host.origin}${UNDER}`);
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  const fromSubfolder = await snapshotPixels(page);
  const { background } = await page.evaluate(() => window.shading.get());
  const facts = coverage(fromSubfolder, background);
  expect(facts.covered, 'the model covers part of the view').toBeGreaterThan(0.05);
  expect(facts.cornersAreBackground).toBe(true);
  expect(compareImages(atRoot, fromSubfolder, 2).differingFraction, 'the same picture as at the root').toBeLessThan(0.001);
  expect(requestsOutside(), 'requests outside the subfolder or failed').toEqual([]);
  expect(
    host.requests.some((r) => /^\/courses\/shading\/assets\/geometryWorker-.*\.js$/.test(r.path)),
    'the geometry Worker came from the subfolder',
  ).toBe(true);
  expectCleanConsole(log);
});

test('a permalink opened from the subfolder shows its state, as at the root', async ({ page }) => {
  const query = 'mode=enhanced-gooch&model=torus&tessellation=20000&background=%23ffffff&cameraElevation=30&upAxis=z&v=1';
  const log = await openApp(page, query);
  const atRoot = await snapshotPixels(page);
  await page.goto(`${host.origin}${UNDER}?${query}`);
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({
    mode: 'enhanced-gooch',
    model: 'torus',
    background: '#ffffff',
    cameraElevation: 30,
    upAxis: 'z',
  });
  const fromSubfolder = await snapshotPixels(page);
  const facts = coverage(fromSubfolder, '#ffffff');
  expect(facts.covered).toBeGreaterThan(0.05);
  expect(facts.cornersAreBackground, "the link's white background").toBe(true);
  expect(compareImages(atRoot, fromSubfolder, 2).differingFraction).toBeLessThan(0.001);
  // the address bar keeps the subfolder
  expect(new URL(page.url()).pathname).toBe(UNDER);
  expect(requestsOutside()).toEqual([]);
  expectCleanConsole(log);
});

test('an embed from the subfolder: the example host page drives it, its snapshot shows the model', async ({ page }) => {
  await page.goto(`${host.origin}${UNDER}embed-example.html`);
  await page.waitForFunction(
    () => (window as unknown as { embedHost?: { events: { type: string }[] } }).embedHost?.events.some((e) => e.type === 'ready'),
    null,
    { timeout: 60_000 },
  );
  const reply = await page.evaluate(async () => {
    type Host = { send(m: object): Promise<{ type: string; value?: unknown }> };
    const embedHost = (window as unknown as { embedHost: Host }).embedHost;
    await embedHost.send({ type: 'set', patch: { mode: 'toon', background: '#000000' } });
    return embedHost.send({ type: 'snapshot' });
  });
  const pixels = decode(String(reply.value));
  const facts = coverage(pixels, '#000000');
  expect(facts.covered, 'the embed draws its model').toBeGreaterThan(0.05);
  expect(facts.cornersAreBackground).toBe(true);
  const frame = page.frames().find((f) => f !== page.mainFrame())!;
  expect(new URL(frame.url()).pathname).toBe(`${UNDER}index.html`);
  await expect(frame.locator('#app')).toHaveClass(/embedded/);
  expect(await frame.evaluate(() => window.shading.get().mode)).toBe('toon');
  expect(requestsOutside()).toEqual([]);
});

test('the Draco decoder (.wasm) comes from the subfolder as application/wasm and decodes a model', async ({ page }) => {
  await page.goto(`${host.origin}${UNDER}`);
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  const draco = await writeDracoGlb(createSphere(1, 4), 16);
  await dropFile(page, { name: 'sphere-draco.glb', bytes: draco.bytes });
  await expect(page.locator('.model-status')).toContainText('Showing sphere-draco.glb');
  expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: 5120 });
  const wasm = host.requests.filter((r) => r.path.endsWith('.wasm'));
  expect(wasm.length).toBeGreaterThan(0);
  for (const request of wasm) expect(request).toMatchObject({ status: 200, type: 'application/wasm' });
  expect(wasm.every((r) => r.path.startsWith(`${UNDER}assets/`))).toBe(true);
  const { background } = await page.evaluate(() => window.shading.get());
  expect(coverage(await snapshotPixels(page), background).covered).toBeGreaterThan(0.05);
});
