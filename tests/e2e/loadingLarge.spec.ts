/**
 * Scale: a 2,000,000-triangle binary PLY (a torus, generated here) loads through the file
 * picker and renders the same picture as the built-in torus of the same radii; load time
 * and memory are measured and printed. Files above the limits are refused with a message
 * naming the limit, before they are read.
 */
import type { Browser, Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { readFileSync, writeFileSync } from 'node:fs';
import { openApp, pictureDifference } from './support/appPage.ts';
import { finishedLoads, shownMessages, waitForNextLoad, writePlyBinary } from './support/badInputCorpus.ts';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { TORUS_MAJOR, TORUS_MINOR } from '../../src/models/curvatureTestSurfaces.ts';

const MB = 1024 * 1024;

function collectPageErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  return errors;
}

/** Float colour read-back of the current view: covered share and the pixels themselves. */
async function colorImage(page: Page): Promise<number[]> {
  return page.evaluate(async () => Array.from((await window.shading.measure('color', 160, 120)).data));
}

/** Resident memory of the browser's renderer and GPU processes (Linux /proc): now and peak. */
async function processMemory(browser: Browser): Promise<{ type: string; rssMB: number; peakMB: number }[]> {
  const session = await browser.newBrowserCDPSession();
  const { processInfo } = (await session.send('SystemInfo.getProcessInfo')) as { processInfo: { type: string; id: number }[] };
  await session.detach();
  const out: { type: string; rssMB: number; peakMB: number }[] = [];
  for (const { type, id } of processInfo) {
    if (type !== 'renderer' && type !== 'GPU') continue;
    try {
      const status = readFileSync(`/proc/${id}/status`, 'utf8');
      const kB = (key: string) => Number(new RegExp(`^${key}:\\s+(\\d+)`, 'm').exec(status)?.[1] ?? NaN);
      out.push({ type, rssMB: kB('VmRSS') / 1024, peakMB: kB('VmHWM') / 1024 });
    } catch {
      // A process that ended meanwhile.
    }
  }
  return out;
}

test('a 2,000,000-triangle binary PLY loads through the file picker and renders like the built-in torus', async ({
  page,
  browser,
}, testInfo) => {
  test.setTimeout(300_000);
  const errors = collectPageErrors(page);
  // The built-in torus (R = 1, r = 0.6) as the reference picture.
  await openApp(page, 'model=torus&tessellation=200000');
  const reference = await colorImage(page);

  // The same torus at 1000 x 1000 quads: 1,000,000 vertices, 2,000,000 triangles.
  const torus = createTorus(TORUS_MAJOR, TORUS_MINOR, 1000, 1000);
  const path = testInfo.outputPath('torus-2m.ply');
  const bytes = writePlyBinary(torus);
  writeFileSync(path, bytes);
  expect(torus.indices.length / 3).toBe(2_000_000);

  const cdp = await page.context().newCDPSession(page);
  // The page's V8 heap plus the ArrayBuffer backing stores it holds (where the mesh arrays live).
  const mainHeap = async () => {
    const usage = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number; backingStorageSize?: number };
    return (usage.usedSize + (usage.backingStorageSize ?? 0)) / MB;
  };
  const heapBefore = await mainHeap();
  // Sample the main thread's heap while loading; the work itself runs in the Workers.
  let heapPeak = heapBefore;
  let sampling = true;
  const sampler = (async () => {
    while (sampling) {
      heapPeak = Math.max(heapPeak, await mainHeap().catch(() => 0));
      await new Promise((r) => setTimeout(r, 250));
    }
  })();

  // Time from the input's change event to the load being finished and then drawn.
  await page.evaluate(() => {
    const w = window as unknown as { fileArrived: number; loadFinished: number };
    document
      .querySelector('input.model-file-input')!
      .addEventListener('change', () => (w.fileArrived = performance.now()), { capture: true });
    const status = document.querySelector('.model-status')!;
    new MutationObserver(() => (w.loadFinished = performance.now())).observe(status, { attributes: true, attributeFilter: ['data-loads'] });
  });
  const before = await finishedLoads(page);
  // By path: the browser reads the file from disk, as with a real file picker.
  await page.setInputFiles('input.model-file-input', path);
  await waitForNextLoad(page, before);
  const drawn = await page.evaluate(() => performance.now());
  sampling = false;
  await sampler;
  const timing = await page.evaluate(() => {
    const { fileArrived, loadFinished } = window as unknown as { fileArrived: number; loadFinished: number };
    return { fileArrived, loadFinished };
  });

  const info = await page.evaluate(() => window.shading.modelInfo());
  expect(info).toMatchObject({ vertexCount: 1_000_000, triangleCount: 2_000_000 });
  await expect(page.locator('.model-status')).toContainText('Showing torus-2m.ply: PLY, 2,000,000 triangles');
  expect(await shownMessages(page)).toEqual([]);

  const loaded = await colorImage(page);
  const difference = pictureDifference(reference, loaded);
  const heapAfter = await mainHeap();
  const processes = await processMemory(browser);
  const renderer = processes.filter((p) => p.type === 'renderer').sort((a, b) => b.peakMB - a.peakMB)[0];
  const gpu = processes.find((p) => p.type === 'GPU');
  console.log(
    [
      `2M-triangle PLY (${(bytes.length / MB).toFixed(1)} MB): ${(timing.loadFinished - timing.fileArrived).toFixed(0)} ms from the file's arrival to the loaded model, ` +
        `${(drawn - timing.fileArrived).toFixed(0)} ms to the drawn frame (geometry preparation ${info!.prepareMilliseconds.toFixed(0)} ms)`,
      `main-thread JS heap with ArrayBuffers: ${heapBefore.toFixed(0)} MB before, peak sampled ${heapPeak.toFixed(0)} MB, ${heapAfter.toFixed(0)} MB after`,
      `renderer process (page and its Workers): ${renderer?.rssMB.toFixed(0)} MB resident now, peak ${renderer?.peakMB.toFixed(0)} MB; GPU process (SwiftShader): ${gpu?.rssMB.toFixed(0)} MB now, peak ${gpu?.peakMB.toFixed(0)} MB`,
      `picture against the built-in torus: ${(difference.coverageMismatch * 100).toFixed(2)} % of pixels covered in one only, mean colour difference ${difference.meanColorDifference.toExponential(2)} over ${(difference.covered * 100).toFixed(1)} % covered`,
    ].join('\n'),
  );

  // The same shape: the same pixels covered (up to the coarser tessellation's silhouette)
  // and the same shading.
  expect(difference.covered).toBeGreaterThan(0.2);
  expect(difference.coverageMismatch).toBeLessThan(0.01);
  expect(difference.meanColorDifference).toBeLessThan(0.01);
  // The Workers keep the big arrays; the main thread's heap holds only what the GPU needs.
  expect(heapAfter).toBeLessThan(heapBefore + 200);
  expect(renderer?.peakMB ?? Infinity).toBeLessThan(2048);
  expect(errors).toEqual([]);
});

test('a file above 256 MiB is refused with the limit named before it is read, and the model stays', async ({ page }) => {
  const errors = collectPageErrors(page);
  await openApp(page);
  const previous = await page.evaluate(() => window.shading.modelInfo());
  const before = await finishedLoads(page);
  // A sparse 257 MiB file built in the page (one 1 MiB chunk repeated): no bytes cross the protocol.
  const elapsed = await page.evaluate(() => {
    const chunk = new Uint8Array(1024 * 1024);
    const file = new File(
      Array.from({ length: 257 }, () => chunk),
      'scan.ply',
    );
    const transfer = new DataTransfer();
    transfer.items.add(file);
    const target = document.getElementById('viewport')!;
    const start = performance.now();
    const refused = new Promise<number>((resolve) => {
      const status = document.querySelector('.model-status')!;
      new MutationObserver(() => resolve(performance.now() - start)).observe(status, { attributes: true, attributeFilter: ['data-loads'] });
    });
    for (const type of ['dragenter', 'dragover', 'drop'])
      target.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: transfer }));
    return refused;
  });
  await waitForNextLoad(page, before);
  const last = (await shownMessages(page)).pop() ?? '';
  expect(last).toContain('"scan.ply"');
  expect(last).toContain('the file is 257.0 MB, above the limit of 256.0 MB per model');
  // Refused at once: reading 257 MB and parsing would take seconds here.
  console.log(`257 MiB file refused after ${elapsed.toFixed(0)} ms`);
  expect(elapsed).toBeLessThan(500);
  expect(await page.evaluate(() => window.shading.modelInfo())).toEqual(previous);
  expect(errors).toEqual([]);
});
