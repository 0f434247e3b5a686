/**
 * The still frame (issue 11, point 5): once the view rests, one frame supersampled 2 x 2,
 * then nothing while idle. Pictures are screenshots of the canvas (what the screen shows),
 * the 1x one taken while the mouse still holds the orbit, the still one after release.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { PNG } from 'pngjs';
import { writeFileSync } from 'node:fs';
import {
  openApp,
  canvasScreenshot,
  waitForStillFrame,
  expectCleanConsole,
  agreementAwayFromEdges,
  rgb,
  colorDistance as distance,
  type Pixels,
} from './support/appPage.ts';
import type { Settings } from '../../src/settings/Settings.ts';

const frames = (page: Page) => page.evaluate(() => window.shading.frames());

/** Presses on the canvas (right of a split view's divider, left of the panel) and orbits a little; the button stays down. */
async function startOrbit(page: Page): Promise<void> {
  const box = (await page.locator('#viewport').boundingBox())!;
  const [x, y] = [box.x + box.width * 0.5, box.y + box.height * 0.5];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(x + i * 5, y + i);
  await page.evaluate(() => window.shading.ready()); // the last move is drawn
}

/** The 1x frame (mouse held after an orbit) and the still frame of the same view (after release). */
async function movingAndStill(page: Page): Promise<{ moving: Pixels; still: Pixels }> {
  await startOrbit(page);
  const moving = await canvasScreenshot(page);
  expect((await frames(page)).showingStill).toBe(false);
  await page.mouse.up();
  await waitForStillFrame(page);
  return { moving, still: await canvasScreenshot(page) };
}

/** Saves the two pictures' crops side by side, enlarged 3x (nearest), in the test's output folder, to look at. */
function saveCrops(name: string, a: Pixels, b: Pixels, x0: number, y0: number, width: number, height: number): void {
  const scale = 3;
  const out = new PNG({ width: 2 * width * scale + 4, height: height * scale });
  out.data.fill(255);
  [a, b].forEach((image, k) => {
    for (let y = 0; y < height * scale; y++) {
      for (let x = 0; x < width * scale; x++) {
        const from = 4 * ((y0 + Math.floor(y / scale)) * image.width + x0 + Math.floor(x / scale));
        const to = 4 * (y * out.width + k * (width * scale + 4) + x);
        for (let c = 0; c < 4; c++) out.data[to + c] = image.data[from + c];
      }
    }
  });
  writeFileSync(test.info().outputPath(`${name}.png`), PNG.sync.write(out));
}

test('after an orbit stops, one still frame is drawn, then nothing while idle; none while the mouse holds the orbit', async ({ page }) => {
  const log = await openApp(page, 'model=bumpy');
  await waitForStillFrame(page);
  const atRest = await frames(page);

  await startOrbit(page);
  const held = await frames(page);
  expect(held.rendered).toBeGreaterThan(atRest.rendered); // the orbit drew 1x frames
  expect(held.still).toBe(atRest.still);
  // holding the button without moving is not rest: the next move may come at any moment (a
  // negative: no still frame may come while held, watched for a while, not waited for)
  await page.waitForTimeout(1000);
  expect(await frames(page)).toEqual({ ...held, showingStill: false });

  await page.mouse.up();
  await waitForStillFrame(page);
  const released = await frames(page);
  expect(released.still).toBe(held.still + 1);
  expect(released.rendered).toBe(held.rendered + 1); // that one frame is the still frame
  // a negative (nothing may be drawn while idle after the still frame): watched for a while, not waited for
  await page.waitForTimeout(1000);
  expect(await frames(page)).toEqual(released);

  // a wheel step has no "end": the pause after it is the rest
  const box = (await page.locator('#viewport').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 120);
  await page.waitForFunction((before) => window.shading.frames().rendered > before, released.rendered);
  await waitForStillFrame(page);
  const zoomed = await frames(page);
  expect(zoomed.still).toBe(released.still + 1);
  // a negative (nothing more is drawn while idle): watched for a while, not waited for
  await page.waitForTimeout(1000);
  expect(await frames(page)).toEqual(zoomed);
  expect(await page.evaluate(() => window.shading.resources().supersamplePass)).toBe(true);
  expectCleanConsole(log);
});

test('the still frame antialiases toon band edges the 1x frame leaves stair-stepped, keeps silhouettes antialiased, and equals 1x away from edges', async ({
  page,
}) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=toon');
  await waitForStillFrame(page);
  const { moving, still } = await movingAndStill(page);
  saveCrops('toon-band-and-silhouette-1x-vs-still', moving, still, 120, 180, 110, 120);

  // Inside the sphere (5 px from the background), 1x shows only the toon bands' colours:
  // a band edge is a step between two values. The still frame has values between them.
  const background = rgb(moving, 2, 2);
  const inside = (x: number, y: number) => {
    for (let dy = -5; dy <= 5; dy++)
      for (let dx = -5; dx <= 5; dx++) if (distance(rgb(moving, x + dx, y + dy), background) <= 2) return false;
    return true;
  };
  const counts = new Map<string, number>();
  const insidePixels: [number, number][] = [];
  for (let y = 5; y < moving.height - 5; y++) {
    for (let x = 5; x < moving.width - 5; x++) {
      if (!inside(x, y)) continue;
      insidePixels.push([x, y]);
      const key = rgb(moving, x, y).join(',');
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
  }
  const bands = [...counts.entries()].filter(([, n]) => n > 0.01 * insidePixels.length).map(([key]) => key.split(',').map(Number));
  const between = (image: Pixels) => insidePixels.filter(([x, y]) => bands.every((band) => distance(rgb(image, x, y), band) > 2)).length;
  const [betweenMoving, betweenStill] = [between(moving), between(still)];

  // the silhouette: on each row crossing it on the left, a pixel between model and background
  const softRows = (image: Pixels) => {
    let rows = 0,
      soft = 0;
    for (let y = 100; y < 500; y++) {
      const x = Array.from({ length: image.width / 2 }, (_, i) => i).find((i) => distance(rgb(image, i, y), background) > 2);
      if (x === undefined || x === 0) continue;
      rows++;
      const edge = rgb(image, x, y),
        inner = rgb(image, x + 3, y);
      if (distance(edge, inner) > 2) soft++;
    }
    return soft / Math.max(1, rows);
  };
  const flat = agreementAwayFromEdges(moving, still, 2);
  console.log(
    `toon sphere: ${bands.length} band colours on ${insidePixels.length} inside pixels; pixels between bands: 1x ${betweenMoving}, still ${betweenStill}; ` +
      `silhouette rows with an intermediate edge pixel: 1x ${(100 * softRows(moving)).toFixed(0)} %, still ${(100 * softRows(still)).toFixed(0)} %; ` +
      `away from edges ${flat.compared} px, ${(100 * flat.differing).toFixed(3)} % differ by > 2`,
  );
  expect(bands.length).toBeGreaterThanOrEqual(3);
  expect(betweenMoving).toBeLessThan(0.001 * insidePixels.length);
  expect(betweenStill).toBeGreaterThan(300); // the band edges run for several hundred pixels
  // both about equally: the canvas's own multisampling (4 samples) and the still frame's 2x2
  expect(softRows(moving)).toBeGreaterThan(0.7);
  expect(softRows(still)).toBeGreaterThan(0.7);
  expect(flat.compared).toBeGreaterThan(100_000);
  expect(flat.differing).toBeLessThan(0.001);
});

/** mean |L(x+1) - L(x)| across 2x2-quad boundaries over the same within quads, on covered pixels. */
function quadBlockiness(image: Pixels, background: number[]): number {
  const luminance = (x: number, y: number) => {
    const [r, g, b] = rgb(image, x, y);
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
  };
  let across = 0,
    acrossCount = 0,
    within = 0,
    withinCount = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x + 1 < image.width; x++) {
      if (distance(rgb(image, x, y), background) <= 2 || distance(rgb(image, x + 1, y), background) <= 2) continue;
      const d = Math.abs(luminance(x + 1, y) - luminance(x, y));
      // columns 2k and 2k+1 share a quad (x counts from the canvas's left, as GL's does)
      if (x % 2 === 0) {
        within += d;
        withinCount++;
      } else {
        across += d;
        acrossCount++;
      }
    }
  }
  return across / acrossCount / (within / withinCount);
}

test('on bumpy with the shape-operator estimator, the still frame has no 2x2 blocks in the enhanced shading where the 1x frame has them, and equals 1x away from edges', async ({
  page,
}) => {
  // the dFdx shape-operator estimator: its curvature is constant over each 2x2 quad of pixels
  // without the detail floor, whose band leaves less fine detail for the quads to show
  await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong&curvatureMethod=shape-operator&detailSigma=0');
  await waitForStillFrame(page);
  const { moving, still } = await movingAndStill(page);
  saveCrops('bumpy-feature-lines-1x-vs-still', moving, still, 300, 200, 130, 130);
  const background = rgb(moving, 2, 2);
  const [blockyMoving, blockyStill] = [quadBlockiness(moving, background), quadBlockiness(still, background)];
  const flat = agreementAwayFromEdges(moving, still, 3);
  console.log(
    `bumpy enhanced Blinn-Phong: luminance quad blockiness 1x ${blockyMoving.toFixed(3)}, still ${blockyStill.toFixed(3)}; away from edges ${flat.compared} px, ${(100 * flat.differing).toFixed(3)} % differ by > 3`,
  );
  expect(blockyMoving).toBeGreaterThan(1.04);
  expect(Math.abs(blockyStill - 1)).toBeLessThan(Math.min(0.02, (blockyMoving - 1) / 3));
  expect(flat.compared).toBeGreaterThan(50_000);
  expect(flat.differing).toBeLessThan(0.005);
});

test('comparison layouts: the still frame is the same split, side-by-side and difference composition, supersampled', async ({ page }) => {
  const log = await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-toon&compare=split&splitPosition=0.4');
  const results: string[] = [];
  for (const layout of ['split', 'side-by-side', 'difference'] as Settings['compare'][]) {
    await page.evaluate((compare) => window.shading.set({ compare }), layout);
    await waitForStillFrame(page);
    const { moving, still } = await movingAndStill(page);
    saveCrops(`${layout}-1x-vs-still`, moving, still, layout === 'split' ? 280 : 100, 40, 110, 110);
    const flat = agreementAwayFromEdges(moving, still, 2);
    // and it is the still frame, not the 1x one: edges differ
    let edgesDiffer = 0;
    for (let i = 0; i < moving.data.length; i += 4)
      if (distance([moving.data[i], moving.data[i + 1], moving.data[i + 2]], [still.data[i], still.data[i + 1], still.data[i + 2]]) > 10)
        edgesDiffer++;
    results.push(
      `${layout}: ${flat.compared} px away from edges, ${(100 * flat.differing).toFixed(3)} % differ by > 2; ${edgesDiffer} px differ by > 10`,
    );
    expect(flat.compared, layout).toBeGreaterThan(100_000);
    // the difference view's thin lines: 2x2 samples find some that a 1x pixel's one sample misses
    expect(flat.differing, layout).toBeLessThan(layout === 'difference' ? 0.003 : 0.001);
    expect(edgesDiffer, layout).toBeGreaterThan(50);
    if (layout === 'side-by-side') {
      // each half still shows a whole sphere: its centre is on the model
      for (const x of [still.width / 4, (3 * still.width) / 4])
        expect(distance(rgb(still, x, still.height / 2), rgb(still, 2, 2)), layout).toBeGreaterThan(20);
    }
  }
  console.log(results.join('\n'));
  expectCleanConsole(log);
});

test('no still frame while the context is lost; after it comes back (by itself or restored), the still frame does too', async ({
  page,
}) => {
  const log = await openApp(page, 'model=sphere&tessellation=10000&mode=toon');
  await waitForStillFrame(page);
  const lose = (restore: boolean) =>
    page.evaluate(async (restore) => {
      const canvas = document.getElementById('viewport') as HTMLCanvasElement;
      // a lost context hands out no extensions: keep the one that lost it
      const held = window as unknown as { loseContext?: WEBGL_lose_context };
      const extension = (held.loseContext ??= canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!);
      const event = restore ? 'webglcontextrestored' : 'webglcontextlost';
      const happened = new Promise((resolve) => canvas.addEventListener(event, resolve, { once: true }));
      if (restore) extension.restoreContext();
      else extension.loseContext();
      await happened;
    }, restore);
  // The app asks for a lost context back by itself, once per showing (embedVisibility): the
  // first loss comes back with its still frame, a second one stays lost until restored.
  const restoredByApp = page.evaluate(
    () => new Promise((resolve) => document.getElementById('viewport')!.addEventListener('webglcontextrestored', resolve, { once: true })),
  );
  await lose(false);
  await restoredByApp;
  await waitForStillFrame(page);
  await lose(false);
  const lost = await frames(page);
  expect(lost.showingStill).toBe(false);
  expect(await page.evaluate(() => window.shading.resources().supersamplePass)).toBe(false);
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-toon' })); // a change while lost: nothing can be drawn
  // a negative (no still frame while the context is lost): watched for a while, not waited for
  await page.waitForTimeout(1000);
  expect((await frames(page)).still).toBe(lost.still);
  await lose(true);
  await waitForStillFrame(page);
  expect((await frames(page)).still).toBe(lost.still + 1);
  expect(log.errors.filter((e) => !/context/i.test(e))).toEqual([]);
  expect(log.warnings.filter((w) => /webgl/i.test(w) && !/context/i.test(w))).toEqual([]);
});

test.describe('at device pixel ratio 2', () => {
  test.use({ deviceScaleFactor: 2 });

  test('an 800 x 600 canvas (1600 x 1200 pixels) gets a 3200 x 2400 still frame: the same split composition, supersampled', async ({
    page,
  }) => {
    const log = await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-toon&compare=split&splitPosition=0.4');
    await waitForStillFrame(page);
    const { moving, still } = await movingAndStill(page);
    expect([still.width, still.height]).toEqual([1600, 1200]);
    saveCrops('pixel-ratio-2-split-1x-vs-still', moving, still, 560, 80, 200, 200);
    const flat = agreementAwayFromEdges(moving, still, 2);
    let edgesDiffer = 0;
    for (let i = 0; i < moving.data.length; i += 4)
      if (distance([moving.data[i], moving.data[i + 1], moving.data[i + 2]], [still.data[i], still.data[i + 1], still.data[i + 2]]) > 10)
        edgesDiffer++;
    console.log(
      `pixel ratio 2, split: ${flat.compared} px away from edges, ${(100 * flat.differing).toFixed(3)} % differ by > 2; ${edgesDiffer} px differ by > 10`,
    );
    expect(flat.compared).toBeGreaterThan(400_000);
    expect(flat.differing).toBeLessThan(0.001);
    expect(edgesDiffer).toBeGreaterThan(50);
    expectCleanConsole(log);
  });

  test('a 1280 x 800 canvas would need 5120 x 3200: over the budget, it stays 1x and draws nothing more', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    const log = await openApp(page, 'model=sphere&tessellation=10000&mode=toon');
    const drawn = await frames(page);
    // a negative (no still frame over the budget): watched for a while, not waited for
    await page.waitForTimeout(1000);
    expect(await frames(page)).toEqual({ ...drawn, still: 0, showingStill: false });
    expect(await page.evaluate(() => window.shading.resources().supersamplePass)).toBe(false);
    expectCleanConsole(log);
  });
});

test('no still frame with the seed estimator, whose curvature depends on the pixel size', async ({ page }) => {
  const log = await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong&curvatureMethod=seed');
  const drawn = await frames(page);
  // a negative (no still frame with the seed estimator): watched for a while, not waited for
  await page.waitForTimeout(1000);
  expect(await frames(page)).toEqual({ ...drawn, still: 0, showingStill: false });
  await page.evaluate(() => window.shading.set({ curvatureMethod: 'shape-operator' }));
  await waitForStillFrame(page);
  expectCleanConsole(log);
});
