/**
 * The big-mesh path (issue 14): from GeometryWorkerClient's BIG_MESH_TRIANGLES on, the Worker
 * hands the mesh over only with K(n) and K(n_s), keeps no smoothing inputs, and rebuilds them
 * from copies of the app's arrays at the next sigma. A test hook lowers the threshold to one
 * triangle, so that the default-sized bumpy shape takes that path: what the user sees and
 * reads back must be what the usual path gives.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { compareImages, openApp, snapshotPixels } from './support/appPage.ts';
import { curvatureValues } from './support/curvatureSamples.ts';

declare global {
  interface Window {
    __shadingTestHooks?: { smoothingReply?: Promise<unknown> };
  }
}

/** Over the pixels both cover: the largest difference and the mean |value|; `coverageDiffers` counts pixels one covers and the other not. */
function worstDifference(a: number[], b: number[]): { covered: number; coverageDiffers: number; worst: number; scale: number } {
  let covered = 0;
  let coverageDiffers = 0;
  let worst = 0;
  let scale = 0;
  expect(b.length).toBe(a.length);
  for (let i = 0; i < a.length; i++) {
    if (Number.isFinite(a[i]) !== Number.isFinite(b[i])) coverageDiffers++;
    if (!Number.isFinite(a[i]) || !Number.isFinite(b[i])) continue;
    covered++;
    scale += Math.abs(a[i]);
    worst = Math.max(worst, Math.abs(a[i] - b[i]));
  }
  return { covered, coverageDiffers, worst, scale: scale / covered };
}

test('a mesh on the big-mesh path reads back the same enhanced curvature as on the usual one, also at a new sigma', async ({
  page,
  context,
}) => {
  const query = 'model=bumpy&mode=enhanced-curvature&curvatureMethod=vertex';
  const usualLog = await openApp(page, query);
  const usual = await curvatureValues(page, {});
  const usualResmoothed = await curvatureValues(page, { sigma: 3.5 });

  const big = await context.newPage();
  await big.addInitScript(() => ((window as { __shadingTestHooks?: object }).__shadingTestHooks = { bigMeshTriangles: 1 }));
  const bigLog = await openApp(big, query);
  const handedOver = await curvatureValues(big, {});
  const resmoothed = await curvatureValues(big, { sigma: 3.5 });

  const first = worstDifference(usual, handedOver);
  const second = worstDifference(usualResmoothed, resmoothed);
  console.log(JSON.stringify({ first, second }));
  expect(first.covered).toBeGreaterThan(50_000);
  expect(first.coverageDiffers).toBe(0);
  expect(second.coverageDiffers).toBe(0);
  expect(first.worst).toBeLessThan(1e-5 * first.scale);
  expect(second.worst).toBeLessThan(1e-5 * second.scale);
  // the new sigma changed the picture: the rebuilt smoothing inputs were used, not the old n_s
  expect(worstDifference(handedOver, resmoothed).worst).toBeGreaterThan(0.05 * first.scale);
  const facts = async (p: Page) => {
    const { prepareMilliseconds, ...info } = (await p.evaluate(() => window.shading.modelInfo()))!;
    expect(prepareMilliseconds).toBeGreaterThan(0);
    return info;
  };
  expect(await facts(big)).toEqual(await facts(page));
  expect(await big.locator('.status-message').allTextContents()).toEqual([]);
  expect(usualLog.errors).toEqual([]);
  expect(bigLog.errors).toEqual([]);
});

test('a mode without curvatures on the big-mesh path shows the same enhanced normals as on the usual one, not the plain normals', async ({
  page,
  context,
}) => {
  const query = 'model=bumpy&mode=enhanced-normal';
  const usualLog = await openApp(page, query);
  const usual = await snapshotPixels(page);
  const big = await context.newPage();
  await big.addInitScript(() => ((window as { __shadingTestHooks?: object }).__shadingTestHooks = { bigMeshTriangles: 1 }));
  const bigLog = await openApp(big, query);
  const handedOver = await snapshotPixels(big);
  const same = compareImages(usual, handedOver, 2);
  console.log(JSON.stringify(same));
  expect(same.differingFraction).toBeLessThan(0.001);
  // n_s really took part: the plain normals look otherwise
  await big.evaluate(() => window.shading.set({ mode: 'normal' }));
  await big.evaluate(() => window.shading.ready());
  expect(compareImages(handedOver, await snapshotPixels(big), 2).differingFraction).toBeGreaterThan(0.05);
  expect(usualLog.errors).toEqual([]);
  expect(bigLog.errors).toEqual([]);
});
