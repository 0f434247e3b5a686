import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, waitForStillFrame } from './support/appPage.ts';
import { countUploads, ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, type Uploads } from '../../scripts/uploadCounter.mjs';

// Issue 14, no re-uploads: a derived attribute (n_s, K(n), K(n_s)) coming and going must not
// upload index, position or normal again, and must free its own buffer when it goes.
// A generated sphere of ~100k triangles: large enough that the sizes identify the buffers.

const uploads = (page: Page) => page.evaluate(() => structuredClone((window as unknown as { __uploads: Uploads }).__uploads));

function since(before: Uploads, after: Uploads) {
  const calls = after.calls.slice(before.calls.length);
  const bytes = (target: number) => calls.filter((c) => c.target === target).reduce((s, c) => s + c.bytes, 0);
  return {
    calls,
    indexBytes: bytes(ELEMENT_ARRAY_BUFFER),
    vertexBytes: bytes(ARRAY_BUFFER),
    liveBuffers: after.created - after.deleted - (before.created - before.deleted),
  };
}

test('a probe or a mode switch uploads only the derived attributes it needs, and frees them after', async ({ page }) => {
  await page.addInitScript(countUploads);
  const log = await openApp(page, 'model=sphere&tessellation=100000&mode=blinn-phong');
  const info = (await page.evaluate(() => window.shading.modelInfo()))!;
  expect(info.triangleCount).toBeGreaterThan(90_000);
  const [V, T] = [info.vertexCount, info.triangleCount];
  // The first still frame uploads its pass's full-screen triangle (36 bytes) once; wait for it so
  // that it does not land, depending on timing, inside one of the windows counted below.
  await waitForStillFrame(page);

  // the model itself: the index once (Uint32), position and normal once each
  const loaded = since({ calls: [], created: 0, deleted: 0 }, await uploads(page));
  expect(loaded.indexBytes).toBe(12 * T);
  expect(loaded.calls.filter((c) => c.target === ARRAY_BUFFER && c.bytes === 12 * V)).toHaveLength(2);
  expect(await page.evaluate(() => window.shading.resources().attributes)).toEqual(['normal', 'position']);

  // a mode that draws n_s and back: n_s (and the vertex curvatures) come and go, the mesh stays
  const needed = (3 + 2) * 4 * V; // n_s (3 floats), the pair K(n_b), K(n_s) of n' (2 floats)
  const before = await uploads(page);
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-blinn-phong' }));
  expect(await page.evaluate(() => window.shading.resources().attributes)).toEqual([
    'normal',
    'position',
    'sharpeningCurvature',
    'smoothNormal',
  ]);
  const added = since(before, await uploads(page));
  expect(added.indexBytes).toBe(0);
  expect(added.vertexBytes).toBeLessThanOrEqual(needed);
  expect(added.liveBuffers).toBe(2);
  await page.evaluate(() => window.shading.set({ mode: 'blinn-phong' }));
  const back = since(before, await uploads(page));
  expect(back.indexBytes).toBe(0);
  expect(back.vertexBytes).toBe(added.vertexBytes); // removing uploads nothing
  expect(back.liveBuffers).toBe(0);

  // the probe reads n_s, K(n) and the pair, which blinn-phong does not draw (the page's probe
  // then stays open and re-reads after each settings change, so it comes after the switch)
  const probeNeeded = (3 + 1 + 2) * 4 * V;
  for (let probe = 0; probe < 2; probe++) {
    const before = await uploads(page);
    const reading = await page.evaluate(() => window.shading.probe(400, 300));
    expect(reading?.covered).toBe(true);
    expect(reading!.smoothedNormal.some((c) => c !== 0)).toBe(true);
    const step = since(before, await uploads(page));
    expect(step.indexBytes, `probe ${probe + 1}: index re-uploaded`).toBe(0);
    expect(step.vertexBytes, `probe ${probe + 1}: vertex bytes uploaded`).toBeLessThanOrEqual(probeNeeded);
    expect(
      step.calls.filter((c) => c.bytes === 12 * V),
      'only n_s of the 12-bytes-a-vertex arrays',
    ).toHaveLength(1);
    expect(step.liveBuffers, `probe ${probe + 1}: buffers left alive`).toBe(0);
    expect(await page.evaluate(() => window.shading.resources().attributes)).toEqual(['normal', 'position']);
  }

  expect(log.errors).toEqual([]);
});
