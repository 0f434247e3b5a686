/**
 * Loading models from outside: every format round-trips a known mesh through the file
 * picker or a drop, every bad input of the corpus gets a message naming the file while the
 * previous model stays and renders, URLs (cache, 404, CORS, offline, non-http), the
 * progress bar on a slow download, and cancellation by a newer model.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { openApp } from './support/appPage.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import {
  badInputCorpus,
  chooseFile,
  dropFile,
  finishedLoads,
  modelCoverage,
  shownMessages,
  waitForNextLoad,
  writeGlb,
  writeGltf,
  writeObj,
  writePlyAscii,
  writePlyBinary,
  writeStlAscii,
  writeStlBinary,
  type ModelFile,
} from './support/badInputCorpus.ts';

const encode = (s: string) => new TextEncoder().encode(s);
const sphere = createSphere(1, 4); // 2562 vertices, 5120 triangles
const SPHERE_VERTICES = 2562;
const SPHERE_TRIANGLES = 5120;

function collectPageErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  return errors;
}

const roundTrips: ModelFile[] = [
  { name: 'sphere-ascii.ply', bytes: writePlyAscii(sphere) },
  { name: 'sphere-little-endian.ply', bytes: writePlyBinary(sphere, true) },
  { name: 'sphere-big-endian.ply', bytes: writePlyBinary(sphere, false) },
  { name: 'sphere.obj', bytes: encode(writeObj(sphere, 4)) },
  { name: 'sphere-ascii.stl', bytes: encode(writeStlAscii(sphere)) },
  { name: 'sphere-binary.stl', bytes: writeStlBinary(sphere) },
  { name: 'sphere.gltf', bytes: encode(writeGltf(sphere)) },
  { name: 'sphere.glb', bytes: writeGlb(sphere) },
];

test.describe('formats', () => {
  test('each format round-trips an icosphere: the same vertex and face counts after welding', async ({ page }) => {
    const errors = collectPageErrors(page);
    await openApp(page);
    for (const [i, file] of roundTrips.entries()) {
      // Alternate the two ways in.
      await (i % 2 === 0 ? chooseFile(page, file) : dropFile(page, file));
      const info = await page.evaluate(() => window.shading.modelInfo());
      expect(info, file.name).toMatchObject({ vertexCount: SPHERE_VERTICES, triangleCount: SPHERE_TRIANGLES });
      expect(info!.radius, file.name).toBeCloseTo(1, 4);
      await expect(page.locator('.model-status')).toContainText(`Showing ${file.name}`);
      expect(await modelCoverage(page), file.name).toBeGreaterThan(0.05);
    }
    expect(await shownMessages(page)).toEqual([]);
    expect(errors).toEqual([]);
  });

  test('a glTF with several nodes is merged with its node transforms', async ({ page }) => {
    await openApp(page);
    await dropFile(page, {
      name: 'three-spheres.glb',
      bytes: writeGlb(sphere, {
        translations: [
          [0, 0, 0],
          [4, 0, 0],
          [-4, 0, 0],
        ],
      }),
    });
    const info = await page.evaluate(() => window.shading.modelInfo());
    expect(info).toMatchObject({ vertexCount: 3 * SPHERE_VERTICES, triangleCount: 3 * SPHERE_TRIANGLES });
    // Bounding box 10 x 2 x 2 around the centre: radius = distance to a vertex at x = +-5.
    expect(info!.radius).toBeGreaterThan(4.9);
    expect(info!.radius).toBeLessThan(5.1);
    await expect(page.locator('.model-status')).toContainText('3 meshes merged');
  });

  test('a wrong extension still loads, and says so', async ({ page }) => {
    await openApp(page);
    await chooseFile(page, { name: 'really-a-ply.stl', bytes: writePlyBinary(sphere) });
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: SPHERE_TRIANGLES });
    await expect(page.locator('.model-status')).toContainText('ends in .stl but the content is PLY');
  });

  test('the loaded model works in every mode and with a new sigma', async ({ page }) => {
    await openApp(page);
    await chooseFile(page, { name: 'sphere.glb', bytes: writeGlb(sphere) });
    await page.evaluate(() => window.shading.set({ sigma: 4 }));
    for (const mode of ['blinn-phong', 'enhanced-toon', 'enhanced-gooch', 'curvature', 'normal'] as const) {
      await page.evaluate((m) => window.shading.set({ mode: m }), mode);
      expect(await modelCoverage(page), mode).toBeGreaterThan(0.05);
    }
    expect(await shownMessages(page)).toEqual([]);
  });
});

test.describe('bad input', () => {
  const corpus = badInputCorpus();

  test(`a corpus of ${corpus.length} bad files: each is named in a clear message, the previous model stays and renders`, async ({
    page,
  }) => {
    test.setTimeout(300_000);
    expect(corpus.length).toBeGreaterThanOrEqual(30);
    const errors = collectPageErrors(page);
    await openApp(page);
    await chooseFile(page, { name: 'previous.ply', bytes: writePlyBinary(sphere) });
    const previous = await page.evaluate(() => window.shading.modelInfo());
    const coverage = await modelCoverage(page);
    expect(coverage).toBeGreaterThan(0.05);
    for (const [i, bad] of corpus.entries()) {
      const messagesBefore = (await shownMessages(page)).length;
      await (i % 2 === 0 ? chooseFile(page, bad) : dropFile(page, bad));
      const messages = await shownMessages(page);
      const last = messages[messages.length - 1] ?? '';
      expect(messages.length === 4 || messages.length > messagesBefore, `${bad.what}: a new message`).toBe(true);
      expect(last, bad.what).toContain(`"${bad.name}"`);
      expect(last, bad.what).toMatch(bad.expected);
      expect(await page.evaluate(() => window.shading.modelInfo()), `${bad.what}: the previous model stays`).toEqual(previous);
      expect(await modelCoverage(page), `${bad.what}: the previous model still renders`).toBeCloseTo(coverage, 5);
      await expect(page.locator('.model-status')).toContainText('Showing previous.ply');
    }
    // It still works: a new sigma and a new model.
    await page.evaluate(() => window.shading.set({ sigma: 3 }));
    await chooseFile(page, { name: 'after.stl', bytes: writeStlBinary(sphere) });
    await expect(page.locator('.model-status')).toContainText('Showing after.stl');
    expect(errors, 'uncaught exceptions').toEqual([]);
  });

  test("a refused file's message goes when a good file is shown; a message about something else stays", async ({ page }) => {
    const errors = collectPageErrors(page);
    await openApp(page);
    // a problem of another kind: the browser refuses the clipboard, so "copy link" fails
    await page.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new DOMException('Write permission denied.', 'NotAllowedError'));
    });
    await page.getByRole('button', { name: 'copy link' }).click();
    await expect(page.locator('.status-message')).toContainText('Could not copy to the clipboard');
    const refused = badInputCorpus()[0];
    await dropFile(page, refused);
    expect((await shownMessages(page)).filter((m) => m.includes(`"${refused.name}"`))).toHaveLength(1);
    await dropFile(page, { name: 'good.obj', bytes: encode(writeObj(sphere, 1)) });
    await expect(page.locator('.model-status')).toContainText('Showing good.obj');
    const messages = await shownMessages(page);
    expect(
      messages.filter((m) => m.includes(refused.name)),
      "the refused file's message",
    ).toEqual([]);
    expect(
      messages.filter((m) => m.includes('Could not copy to the clipboard')),
      'still true: nothing was copied',
    ).toHaveLength(1);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({
      vertexCount: SPHERE_VERTICES,
      triangleCount: SPHERE_TRIANGLES,
    });
    expect(await modelCoverage(page)).toBeGreaterThan(0.05);
    // a later refusal is shown again, above the good model, which stays
    await dropFile(page, refused);
    expect((await shownMessages(page)).filter((m) => m.includes(`"${refused.name}"`))).toHaveLength(1);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: SPHERE_TRIANGLES });
    expect(errors).toEqual([]);
  });

  test('dropping something that is not a file says so', async ({ page }) => {
    await openApp(page);
    await page.evaluate(() => {
      const transfer = new DataTransfer();
      transfer.setData('text/plain', 'hello');
      document
        .getElementById('viewport')!
        .dispatchEvent(new DragEvent('drop', { bubbles: true, cancelable: true, dataTransfer: transfer }));
    });
    await expect(page.locator('.status-message').last()).toContainText('Nothing to load');
  });
});

test.describe('URLs', () => {
  const host = 'https://models.test.invalid';
  const body = Buffer.from(writePlyBinary(sphere));

  test('?model=<url> downloads, keeps the URL in the address bar, and the Cache API serves the next visit', async ({ page }) => {
    let requests = 0;
    await page.route(`${host}/**`, (route) => {
      requests++;
      return route.fulfill({
        status: 200,
        body,
        headers: { 'access-control-allow-origin': '*', 'content-type': 'application/octet-stream' },
      });
    });
    const errors = collectPageErrors(page);
    await openApp(page, `model=${encodeURIComponent(`${host}/scans/sphere.ply`)}&mode=gooch`);
    await page.waitForFunction(() => (document.querySelector('.model-status') as HTMLElement).dataset.state === 'loaded');
    await page.evaluate(() => window.shading.ready());
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({
      vertexCount: SPHERE_VERTICES,
      triangleCount: SPHERE_TRIANGLES,
    });
    await expect(page.locator('.model-status')).toContainText('downloaded');
    expect(requests).toBe(1);
    await expect.poll(() => new URL(page.url()).searchParams.get('model')).toBe(`${host}/scans/sphere.ply`);
    expect(new URL(page.url()).searchParams.get('mode')).toBe('gooch');

    await page.reload();
    await page.waitForFunction(() => (document.querySelector('.model-status') as HTMLElement | null)?.dataset.state === 'loaded');
    await expect(page.locator('.model-status')).toContainText('from the cache');
    expect(requests, 'second visit: from the Cache API').toBe(1);
    expect(errors).toEqual([]);
  });

  {
    test('a 404 gives a clear message and keeps the model', async ({ page }) => {
      await page.route(`${host}/**`, (route) =>
        route.fulfill({ status: 404, body: 'not here', headers: { 'access-control-allow-origin': '*' } }),
      );
      const expected = /answered 404.*no file at this address/;
      const errors = collectPageErrors(page);
      await openApp(page);
      const before = await page.evaluate(() => window.shading.modelInfo());
      const loads = await finishedLoads(page);
      await page.locator('.lil-gui input[type=text]').last().fill(`${host}/missing/bunny.ply`);
      await page.locator('.lil-gui input[type=text]').last().press('Enter');
      await waitForNextLoad(page, loads);
      const last = (await shownMessages(page)).pop() ?? '';
      expect(last).toContain('"bunny.ply"');
      expect(last).toMatch(expected);
      expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);
      expect(errors).toEqual([]);
    });
  }

  test('URLs that are not http(s) are refused with a message, and the page still starts', async ({ page }) => {
    for (const url of ['javascript:alert(1)', 'file:///etc/passwd', 'ftp://example.org/bunny.ply', 'data:text/plain,v%200%200%200']) {
      const errors = collectPageErrors(page);
      await openApp(page, `model=${encodeURIComponent(url)}`);
      await expect(page.locator('.status-message').last()).toContainText(/only http:\/\/ and https:\/\/ URLs can be loaded/);
      await expect(page.locator('.status-message').last()).toContainText(url.slice(0, 12));
      expect(await page.evaluate(() => window.shading.modelInfo()), url).toMatchObject({ triangleCount: 81_920 });
      expect(errors).toEqual([]);
    }
  });

  test('the catalog lists each entry with its size, and offline gives a clear message', async ({ page, context }) => {
    await openApp(page);
    const catalog = page.locator('.lil-gui', { has: page.locator(':scope > .lil-title', { hasText: 'Online catalog' }) });
    const entries = catalog.locator('.lil-children button');
    const labels = await entries.allTextContents();
    expect(labels.length).toBeGreaterThanOrEqual(5);
    for (const label of labels) expect(label).toMatch(/\((OBJ|binary PLY|PLY|STL|GLB), ~?[\d.]+ MB\)/);
    await catalog.locator(':scope > .lil-title').click();
    await context.setOffline(true);
    const before = await page.evaluate(() => window.shading.modelInfo());
    const loads = await finishedLoads(page);
    await entries.filter({ hasText: 'Stanford Bunny' }).click();
    await waitForNextLoad(page, loads);
    await expect(page.locator('.status-message').last()).toContainText(/"stanford-bunny\.obj".*offline/);
    expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);
    await context.setOffline(false);
  });
});

test.describe('progress and cancellation', () => {
  let server: Server;
  let origin = '';
  const slowBody = Buffer.from(writePlyBinary(createSphere(1, 5)));
  /** Paths whose download the client broke off before the last chunk. */
  const abortedDownloads: string[] = [];

  test.beforeAll(async () => {
    // A throttled server on the loopback: 12 chunks, 250 ms apart, with Content-Length.
    server = createServer((request, response) => {
      if (request.url?.startsWith('/nocors/')) {
        response.writeHead(200, { 'content-type': 'application/octet-stream' });
        response.end(slowBody);
        return;
      }
      response.writeHead(200, {
        'access-control-allow-origin': '*',
        'content-type': 'application/octet-stream',
        'content-length': String(slowBody.length),
      });
      const chunk = Math.ceil(slowBody.length / 12);
      let sent = 0;
      const timer = setInterval(() => {
        response.write(slowBody.subarray(sent, sent + chunk));
        sent += chunk;
        if (sent >= slowBody.length) {
          clearInterval(timer);
          response.end();
        }
      }, 250);
      request.on('close', () => clearInterval(timer));
      response.on('close', () => {
        clearInterval(timer);
        if (!response.writableFinished) abortedDownloads.push(request.url ?? '');
      });
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  });
  test.afterAll(() => new Promise<void>((resolve) => server.close(() => resolve())));

  test('a slow download shows a progress bar that advances', async ({ page }) => {
    await openApp(page);
    const loads = await finishedLoads(page);
    await page.evaluate(() => {
      const seen: number[] = [];
      (window as unknown as { progressSeen: number[] }).progressSeen = seen;
      const bar = document.querySelector('.status-progress progress') as HTMLProgressElement;
      const box = document.querySelector('.status-progress') as HTMLElement;
      new MutationObserver(() => {
        if (!box.hidden && /Downloading/.test(box.textContent ?? '')) seen.push(bar.value);
      }).observe(box, { subtree: true, childList: true, characterData: true, attributes: true });
    });
    await page.locator('.lil-gui input[type=text]').last().fill(`${origin}/slow/sphere5.ply`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await expect(page.locator('.status-progress')).toBeVisible();
    await expect(page.locator('.status-progress')).toContainText(/Downloading sphere5\.ply: [\d.]+ (KB|MB) of [\d.]+ KB/);
    await waitForNextLoad(page, loads);
    const seen = await page.evaluate(() => (window as unknown as { progressSeen: number[] }).progressSeen);
    const between = seen.filter((v) => v > 0 && v < 1);
    expect(between.length, `progress values ${seen.join(', ')}`).toBeGreaterThanOrEqual(3);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: 20_480 });
    await expect(page.locator('.status-progress')).toBeHidden();
  });

  test('a server without CORS headers gives a clear message and keeps the model', async ({ page }) => {
    const errors = collectPageErrors(page);
    await openApp(page);
    const before = await page.evaluate(() => window.shading.modelInfo());
    const loads = await finishedLoads(page);
    await page.locator('.lil-gui input[type=text]').last().fill(`${origin}/nocors/bunny.ply`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await waitForNextLoad(page, loads);
    const last = (await shownMessages(page)).pop() ?? '';
    expect(last).toContain('"bunny.ply"');
    expect(last).toMatch(/does not let this page read the file \(no CORS header/);
    expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(before);
    expect(errors).toEqual([]);
  });

  test('a new model cancels the one still loading', async ({ page }) => {
    const errors = collectPageErrors(page);
    await holdBigPreparedAnswer(page);
    await openApp(page);
    await recordProgressLabels(page);
    // A slow download is aborted by a dropped file.
    const loads = await finishedLoads(page);
    await page.locator('.lil-gui input[type=text]').last().fill(`${origin}/slow/cancelled.ply`);
    await page.locator('.lil-gui input[type=text]').last().press('Enter');
    await expect(page.locator('.status-progress')).toContainText('Downloading cancelled.ply');
    await dropFile(page, { name: 'small.obj', bytes: encode(writeObj(createSphere(1, 2))) }, false);
    await waitForNextLoad(page, loads);
    // the server saw the download's connection closed before its last chunk: it can never finish
    await expect.poll(() => abortedDownloads).toContain('/slow/cancelled.ply');
    await page.evaluate(() => window.shading.ready());
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: 320 });
    await expect(page.locator('.model-status')).toContainText('Showing small.obj');

    // A big mesh still being prepared in the geometry Worker is cancelled by a small one.
    // The Worker's answer for the big mesh is held back (holdBigPreparedAnswer), so the app
    // is still waiting for it when the small one comes, however fast this machine is.
    const big = { name: 'big.stl', bytes: writeStlBinary(createSphere(1, 7)) }; // 327,680 triangles
    const before = await finishedLoads(page);
    await chooseFile(page, big, false);
    // the Worker has finished with the big mesh (its last stage is shown) but its answers are held
    await page.waitForFunction(
      () => {
        const hold = window as unknown as HoldWindow;
        return hold.heldPrepared !== null && hold.progressLabels.some((label) => label.includes('big.stl') && label.endsWith(': done'));
      },
      undefined,
      { timeout: 110_000 },
    );
    await chooseFile(page, { name: 'tetra.ply', bytes: writePlyAscii(createSphere(1, 1)) }, false);
    await page.waitForFunction((n) => Number((document.querySelector('.model-status') as HTMLElement).dataset.loads) >= n + 1, before);
    await page.evaluate(() => window.shading.ready());
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: 80 });
    await expect(page.locator('.model-status')).toContainText('Showing tetra.ply');
    // the stages the app reported for big.stl, in order: parsed, then prepared up to the held answer
    const labels = await page.evaluate(() => (window as unknown as HoldWindow).progressLabels);
    const bigStages = labels
      .filter((label) => label.includes('big.stl'))
      .map((label) => label.split(': ').pop())
      .filter((stage, i, all) => stage !== all[i - 1]);
    const preparing = bigStages.indexOf('Preparing "big.stl" (binary STL, 327,680 triangles)');
    expect(bigStages.slice(0, preparing), 'read and parsed first').toEqual(['Reading big.stl', 'reading binary STL', 'checking triangles']);
    // then every stage of the geometry Worker, in order, up to "done" (whose answer is held)
    const geometryStages = bigStages.slice(preparing + 1);
    const order = ['welding', 'creases', 'shading normals', 'adjacency', 'smoothed normals', 'done'].map((stage) =>
      geometryStages.indexOf(stage),
    );
    expect(
      order.every((index, i) => index >= 0 && (i === 0 || index > order[i - 1])),
      `stages: ${geometryStages.join(' | ')}`,
    ).toBe(true);
    expect(geometryStages[0]).toBe('welding');
    expect(geometryStages.at(-1)).toBe('done');
    // the cancelled job's late answer is dropped: the small model stays
    await page.evaluate(() => (window as unknown as HoldWindow).releasePrepared());
    await page.evaluate(() => window.shading.ready());
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: 80 });
    // The restarted Worker took over the shown mesh: re-smoothing still works.
    await page.evaluate(() => window.shading.set({ sigma: 5 }));
    expect(await modelCoverage(page)).toBeGreaterThan(0.05);
    expect(labels.some((label) => label.includes('tetra.ply'))).toBe(true);
    expect(await page.locator('.model-status').textContent()).not.toContain('big.stl');
    expect(await shownMessages(page)).toEqual([]);
    expect(errors).toEqual([]);
  });
});

interface HoldWindow {
  heldPrepared: (() => void) | null;
  releasePrepared: () => void;
  progressLabels: string[];
}

/**
 * Test hook: the geometry Worker's answers for a mesh over 100k triangles are kept from the
 * app until releasePrepared(), as if the Worker were still busy with it.
 */
async function holdBigPreparedAnswer(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const hold = window as unknown as HoldWindow;
    hold.heldPrepared = null;
    hold.releasePrepared = () => {
      const deliver = hold.heldPrepared;
      hold.heldPrepared = null;
      deliver?.();
    };
    const NativeWorker = window.Worker;
    const setOnMessage = Object.getOwnPropertyDescriptor(Worker.prototype, 'onmessage')!.set!;
    window.Worker = class extends NativeWorker {
      constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options);
        if (!String(url).includes('geometryWorker')) return;
        Object.defineProperty(this, 'onmessage', {
          set: (handler: (event: MessageEvent) => void) => {
            // The Worker answers a prepare in two steps ('unsmoothed' with the mesh, then
            // 'prepared' with n_s): both are kept back; its progress still reaches the app.
            let heldJob: number | null = null;
            const held: MessageEvent[] = [];
            setOnMessage.call(this, (event: MessageEvent) => {
              const data = event.data as { type?: string; jobId?: number; geometry?: { triangleCount: number } };
              if (data.type === 'unsmoothed' && (data.geometry?.triangleCount ?? 0) > 100_000) {
                heldJob = data.jobId ?? null;
                hold.heldPrepared = () => {
                  heldJob = null;
                  for (const message of held.splice(0)) handler.call(this, message);
                };
              }
              if (heldJob !== null && data.jobId === heldJob && data.type !== 'progress') held.push(event);
              else handler.call(this, event);
            });
          },
        });
      }
    };
  });
}

/** Every label the progress bar shows, in order (a MutationObserver misses none, unlike polling). */
async function recordProgressLabels(page: Page): Promise<void> {
  await page.evaluate(() => {
    const labels: string[] = [];
    (window as unknown as HoldWindow).progressLabels = labels;
    const label = document.querySelector('.status-progress span')!;
    new MutationObserver((records) => {
      for (const record of records) for (const node of record.addedNodes) labels.push(node.textContent ?? '');
    }).observe(label, { childList: true });
  });
}

test('the model control names a loaded file, and choosing the built-in model it replaced shows that again', async ({ page }) => {
  const errors = collectPageErrors(page);
  await openApp(page, 'model=sphere&tessellation=10000');
  const builtinTriangles = await page.evaluate(() => window.shading.modelInfo()!.triangleCount);
  const modelControl = page.locator('.lil-controller').filter({ has: page.locator('.lil-name', { hasText: /^model$/ }) });
  await expect(modelControl.locator('.lil-display')).toHaveText('sphere');
  await chooseFile(page, { name: 'my scan.obj', bytes: encode(writeObj(sphere, 4)) });
  await expect(modelControl.locator('.lil-display')).toHaveText('my scan.obj (file)');
  expect(await page.evaluate(() => window.shading.modelInfo()!.triangleCount)).toBe(SPHERE_TRIANGLES);

  await modelControl.locator('select').selectOption('sphere');
  await page.evaluate(() => window.shading.ready());
  await expect(modelControl.locator('.lil-display')).toHaveText('sphere');
  expect(await page.evaluate(() => window.shading.modelInfo()!.triangleCount)).toBe(builtinTriangles);
  expect(builtinTriangles).not.toBe(SPHERE_TRIANGLES);
  expect(errors).toEqual([]);
});
