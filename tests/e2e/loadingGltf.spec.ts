/**
 * glTF beyond a single plain file: Draco- and meshopt-compressed GLB (encoded in this test
 * with the reference encoders) load through a drop or the file picker and weld back to the
 * uncompressed original, with decoders that come from the app's own origin; a .gltf
 * dropped or picked together with its .bin loads, a missing .bin is named.
 */
import type { Page, BrowserContext } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openApp, pictureDifference } from './support/appPage.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import {
  chooseFile,
  chooseFiles,
  dropFile,
  dropFiles,
  finishedLoads,
  shownMessages,
  waitForNextLoad,
  writeGlb,
  writeGltf,
  writeGltfWithBin,
  type ModelFile,
} from './support/badInputCorpus.ts';
import { writeDracoGlb, writeMeshoptGlb } from './support/compressedGltf.ts';

const repositoryRoot = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const sphere = createSphere(1, 4); // 2562 vertices, 5120 triangles
const encode = (s: string) => new TextEncoder().encode(s);

function collectPageErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  return errors;
}

/** Every request of the context (pages and their Workers); anything outside the app's origin is refused. */
async function logRequests(context: BrowserContext, appOrigin: string): Promise<{ all: string[]; foreign: string[] }> {
  const log = { all: [] as string[], foreign: [] as string[] };
  context.on('request', (request) => log.all.push(request.url()));
  await context.route(
    (url) => url.origin !== appOrigin && /^https?:$/.test(url.protocol),
    (route) => {
      log.foreign.push(route.request().url());
      return route.abort();
    },
  );
  return log;
}

interface View {
  vertexCount: number;
  triangleCount: number;
  radius: number;
  /** Float colour read-back of the default view. */
  color: number[];
}

async function currentView(page: Page): Promise<View> {
  return page.evaluate(async () => {
    const info = window.shading.modelInfo()!;
    const image = await window.shading.measure('color', 160, 120);
    return { vertexCount: info.vertexCount, triangleCount: info.triangleCount, radius: info.radius, color: Array.from(image.data) };
  });
}

test.describe('compressed glTF', () => {
  test('Draco and meshopt GLB weld back to the uncompressed original, and their decoders come from the app itself', async ({
    page,
    context,
    baseURL,
  }) => {
    const appOrigin = new URL(baseURL!).origin;
    const requests = await logRequests(context, appOrigin);
    const errors = collectPageErrors(page);
    const draco = await writeDracoGlb(sphere, 16);
    const meshopt = await writeMeshoptGlb(sphere);
    // 16-bit steps (2/65535 of the extent for Draco, 1/32767 for the int16 quantization) are
    // far below the shortest edge of this icosphere (~0.05): no two vertices collapse into one.
    expect([draco.distinctPositions, draco.triangles]).toEqual([2562, 5120]);
    expect([meshopt.distinctPositions, meshopt.triangles]).toEqual([2562, 5120]);
    expect(draco.maxPositionError).toBeLessThan(3e-5);
    expect(meshopt.maxPositionError).toBeLessThan(3e-5);

    await openApp(page);
    await dropFile(page, { name: 'sphere.glb', bytes: writeGlb(sphere) });
    const original = await currentView(page);
    expect(original).toMatchObject({ vertexCount: 2562, triangleCount: 5120 });

    const beforeDecoding = requests.all.length;
    await dropFile(page, { name: 'sphere-draco.glb', bytes: draco.bytes });
    await expect(page.locator('.model-status')).toContainText('Showing sphere-draco.glb: GLB, 5,120 triangles');
    const fromDraco = await currentView(page);
    const dracoRequests = requests.all.slice(beforeDecoding);

    await chooseFile(page, { name: 'sphere-meshopt.glb', bytes: meshopt.bytes });
    await expect(page.locator('.model-status')).toContainText('Showing sphere-meshopt.glb: GLB, 5,120 triangles');
    const fromMeshopt = await currentView(page);

    for (const [name, view, error] of [
      ['draco', fromDraco, draco.maxPositionError],
      ['meshopt', fromMeshopt, meshopt.maxPositionError],
    ] as const) {
      expect({ vertexCount: view.vertexCount, triangleCount: view.triangleCount }, name).toEqual({
        vertexCount: original.vertexCount,
        triangleCount: original.triangleCount,
      });
      expect(Math.abs(view.radius - original.radius), name).toBeLessThanOrEqual(error + 1e-6);
      const difference = pictureDifference(original.color, view.color);
      console.log(
        `${name}: ${(difference.coverageMismatch * 100).toFixed(3)} % of pixels covered in one picture only, mean colour difference ${difference.meanColorDifference.toExponential(2)} over ${(difference.covered * 100).toFixed(1)} % covered`,
      );
      expect(difference.covered, name).toBeGreaterThan(0.2);
      expect(difference.coverageMismatch, name).toBeLessThan(0.002);
      expect(difference.meanColorDifference, name).toBeLessThan(2e-3);
    }

    // The Draco decoder was fetched while decoding, from this app's own assets; nothing left the origin.
    const decoderFiles = dracoRequests.filter((url) => /draco_(decoder|wasm_wrapper)[^/]*\.(wasm|js)$/.test(url));
    expect(
      decoderFiles.some((url) => url.endsWith('.wasm')),
      `requests while decoding Draco: ${dracoRequests.join(', ')}`,
    ).toBe(true);
    expect(
      decoderFiles.every((url) => url.startsWith(`${appOrigin}/`)),
      decoderFiles.join(', '),
    ).toBe(true);
    const outside = requests.all.filter((url) => /^https?:/.test(url) && !url.startsWith(`${appOrigin}/`));
    expect(outside).toEqual([]);
    expect(requests.foreign).toEqual([]);
    expect(await shownMessages(page)).toEqual([]);
    expect(errors).toEqual([]);
  });

  test("the built app contains three's Draco decoder (wasm and its JavaScript wrapper)", () => {
    const assets = resolve(repositoryRoot, process.env.PW_OUT_DIR ?? 'dist', 'assets');
    expect(existsSync(assets), assets).toBe(true);
    const files = readdirSync(assets);
    const library = resolve(repositoryRoot, 'node_modules/three/examples/jsm/libs/draco');
    for (const [prefix, extension, source] of [
      ['draco_decoder-', '.wasm', 'draco_decoder.wasm'],
      ['draco_wasm_wrapper-', '.js', 'draco_wasm_wrapper.js'],
    ]) {
      const reference = readFileSync(resolve(library, source));
      const bundled = files.filter((f) => f.startsWith(prefix) && f.endsWith(extension));
      // The same bytes as three's own copy (Vite copies it as an asset; the gltf/ variant is bundled too).
      expect(
        bundled.some((f) => readFileSync(resolve(assets, f)).equals(reference)),
        `${source} among ${bundled.join(', ')}`,
      ).toBe(true);
    }
  });
});

test.describe('.gltf with a separate .bin', () => {
  const { gltf, bin } = writeGltfWithBin(sphere, 'sphere data.bin');
  const gltfFile: ModelFile = { name: 'sphere.gltf', bytes: encode(gltf) };
  const binFile: ModelFile = { name: 'sphere data.bin', bytes: bin };
  const texture: ModelFile = { name: 'albedo.png', bytes: new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]) };

  test('dropped or picked together, the .gltf loads with its .bin; textures given with it are ignored', async ({ page }) => {
    const errors = collectPageErrors(page);
    await openApp(page);
    // The .bin first: the .gltf is found among the files whatever their order.
    await dropFiles(page, [binFile, gltfFile]);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ vertexCount: 2562, triangleCount: 5120 });
    await expect(page.locator('.model-status')).toContainText('Showing sphere.gltf: glTF, 5,120 triangles');

    await page.evaluate(() => window.shading.set({ model: 'torus' }));
    await chooseFiles(page, [gltfFile, texture, binFile]);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ vertexCount: 2562, triangleCount: 5120 });
    await expect(page.locator('.model-status')).toContainText('the other file given with it was not used: "albedo.png"');
    expect(await shownMessages(page)).toEqual([]);
    expect(errors).toEqual([]);
  });

  test('a missing .bin is named, and the previous model stays', async ({ page }) => {
    const errors = collectPageErrors(page);
    await openApp(page);
    const before = await page.evaluate(() => window.shading.modelInfo());
    await dropFiles(page, [gltfFile, texture]);
    const dropped = (await shownMessages(page)).pop() ?? '';
    expect(dropped).toContain(
      'Could not load "sphere.gltf": its mesh data is in the separate file "sphere data.bin", which was not given with it (given with it: "albedo.png"): drop "sphere.gltf" together with that file, or select them all in the file picker.',
    );
    await chooseFile(page, gltfFile);
    expect((await shownMessages(page)).pop()).toContain(
      'the separate file "sphere data.bin", which was not given with it: drop "sphere.gltf"',
    );
    expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);
    expect(errors).toEqual([]);
  });

  test('a .gltf with a data: URI still loads, alone or with other files', async ({ page }) => {
    await openApp(page);
    await chooseFiles(page, [{ name: 'embedded.gltf', bytes: encode(writeGltf(sphere)) }, binFile]);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ vertexCount: 2562, triangleCount: 5120 });
    await expect(page.locator('.model-status')).toContainText('the other file given with it was not used: "sphere data.bin"');
    expect(await shownMessages(page)).toEqual([]);
  });

  test('?model=<url of a .gltf> fetches its .bin from beside it; a missing .bin is named and the model stays', async ({
    page,
    context,
  }) => {
    const host = 'https://models.test.invalid';
    const served: string[] = [];
    await context.route(`${host}/**`, (route) => {
      const path = decodeURIComponent(new URL(route.request().url()).pathname);
      served.push(path);
      const cors = { 'access-control-allow-origin': '*', 'content-type': 'application/octet-stream' };
      if (path === '/scans/sphere.gltf' || path === '/broken/sphere.gltf') return route.fulfill({ status: 200, body: gltf, headers: cors });
      if (path === '/huge/sphere.gltf') {
        const huge = JSON.parse(gltf) as { buffers: { byteLength: number }[] };
        huge.buffers[0].byteLength = 300 * 1024 * 1024 - gltf.length;
        return route.fulfill({ status: 200, body: JSON.stringify(huge), headers: cors });
      }
      if (path === '/file-uri/sphere.gltf') {
        const local = JSON.parse(gltf) as { buffers: { uri: string }[] };
        local.buffers[0].uri = 'file:///etc/passwd';
        return route.fulfill({ status: 200, body: JSON.stringify(local), headers: cors });
      }
      if (path === '/scans/sphere data.bin') return route.fulfill({ status: 200, body: Buffer.from(bin), headers: cors });
      return route.fulfill({ status: 404, body: 'not here', headers: cors });
    });
    const errors = collectPageErrors(page);
    // every label the progress bar shows
    await page.addInitScript(() => {
      const labels: string[] = [];
      (window as unknown as { progressLabels: string[] }).progressLabels = labels;
      new MutationObserver(() => {
        const bar = document.querySelector<HTMLElement>('.status-progress');
        const label = bar && !bar.hidden ? (bar.textContent ?? '') : '';
        if (label && labels[labels.length - 1] !== label) labels.push(label);
      }).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
    });
    await openApp(page, `model=${encodeURIComponent(`${host}/scans/sphere.gltf`)}`);
    await page.waitForFunction(() => (document.querySelector('.model-status') as HTMLElement).dataset.state === 'loaded');
    await page.evaluate(() => window.shading.ready());
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ vertexCount: 2562, triangleCount: 5120 });
    expect(served).toEqual(['/scans/sphere.gltf', '/scans/sphere data.bin']);
    // the .bin comes the model's own way: with its progress, into the cache of downloaded models
    const labels = await page.evaluate(() => (window as unknown as { progressLabels: string[] }).progressLabels);
    expect(labels.some((label) => label.startsWith('Downloading sphere data.bin'))).toBe(true);

    const before = await page.evaluate(() => window.shading.modelInfo());
    const loads = await finishedLoads(page);
    await page.locator('.lil-gui input[type=text]').last().fill(`${host}/broken/sphere.gltf`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await waitForNextLoad(page, loads);
    const last = (await shownMessages(page)).pop() ?? '';
    expect(last).toContain(
      `Could not load "sphere.gltf": its mesh data is in the separate file "sphere data.bin", which could not be downloaded from ${host}/broken/sphere%20data.bin`,
    );
    expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);

    // A .bin declared larger than the limit is refused before it is fetched.
    const fetchedBefore = served.length;
    await page.locator('.lil-gui input[type=text]').last().fill(`${host}/huge/sphere.gltf`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await waitForNextLoad(page, loads + 1);
    expect((await shownMessages(page)).pop()).toContain(
      '"sphere.gltf": with the buffer files it declares it is 300.0 MB, above the limit of 256.0 MB per model',
    );
    expect(served.slice(fetchedBefore)).toEqual(['/huge/sphere.gltf']);
    expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);

    // Buffer URIs are held to the same rule as model URLs: http(s) only.
    await page.locator('.lil-gui input[type=text]').last().fill(`${host}/file-uri/sphere.gltf`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await waitForNextLoad(page, loads + 2);
    expect((await shownMessages(page)).pop()).toContain(
      '"sphere.gltf": its mesh data "passwd" cannot be loaded: only http:// and https:// URLs can be loaded, not file:',
    );
    expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);

    // loaded again: the .gltf and its .bin both come from the cache, nothing from the server
    const servedBefore = served.length;
    await page.locator('.lil-gui input[type=text]').last().fill(`${host}/scans/sphere.gltf`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await waitForNextLoad(page, loads + 3);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ vertexCount: 2562, triangleCount: 5120 });
    expect(await shownMessages(page)).toEqual([]); // the good load clears the refusals above
    expect(served.slice(servedBefore)).toEqual([]);
    expect(errors).toEqual([]);
  });
});
