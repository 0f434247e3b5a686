// npm run crops [-- --base-url URL]
// Before/after crops for issue 11: enhanced Blinn-Phong with the old default estimator
// (shape-operator) next to the current default, on the built-in bunny and on bumpy, at 800x600
// with the default settings and camera, enlarged 3x (nearest neighbour, so pixels stay
// pixels). The crop is the 160x120 window, inside the model in both pictures, where they
// differ most. Writes docs/crops/<model>.png (old on the left, new on the right).
// Without --base-url it builds the app and serves it with vite preview on a free port.
import { chromium } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { servedBuild } from './servedBuild.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const i = process.argv.indexOf('--base-url');
let baseUrl = i > 0 ? process.argv[i + 1] : null;
const OLD_DEFAULT = 'shape-operator';
const [CROP_W, CROP_H, ZOOM, GAP] = [160, 120, 3, 8];
const BACKGROUND = [0x42, 0x75, 0xfa]; // the default background

const served = await servedBuild(root, 'crops', baseUrl);
baseUrl = served.baseUrl;
const { preview } = served;

const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });

await installSettledEvaluate(browser);

async function picture(query) {
  const page = await browser.newPage({ viewport: { width: 800, height: 600 }, deviceScaleFactor: 1 });
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await page.goto(new URL(`./?${query}`, baseUrl).href);
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  const settings = await page.evaluate(() => window.shading.get());
  const dataUrl = await page.evaluate(() => window.shading.snapshot());
  await page.close();
  return { settings, png: PNG.sync.read(Buffer.from(dataUrl.split(',')[1], 'base64')) };
}

const isModel = (png, x, y) => {
  const j = 4 * (y * png.width + x);
  return Math.abs(png.data[j] - BACKGROUND[0]) + Math.abs(png.data[j + 1] - BACKGROUND[1]) + Math.abs(png.data[j + 2] - BACKGROUND[2]) > 6;
};

/** Summed-area table of a per-pixel value: any window's sum in O(1). */
function integral(width, height, value) {
  const table = new Float64Array((width + 1) * (height + 1));
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++)
      table[(y + 1) * (width + 1) + x + 1] =
        value(x, y) + table[y * (width + 1) + x + 1] + table[(y + 1) * (width + 1) + x] - table[y * (width + 1) + x];
  }
  return (x0, y0, w, h) =>
    table[(y0 + h) * (width + 1) + x0 + w] -
    table[y0 * (width + 1) + x0 + w] -
    table[(y0 + h) * (width + 1) + x0] +
    table[y0 * (width + 1) + x0];
}

/** The crop window (8-px grid) inside the model in both pictures where they differ most. */
function mostDifferentWindow(a, b) {
  const outside = integral(a.width, a.height, (x, y) => (isModel(a, x, y) && isModel(b, x, y) ? 0 : 1));
  const difference = integral(a.width, a.height, (x, y) => {
    const j = 4 * (y * a.width + x);
    return Math.abs(a.data[j] - b.data[j]) + Math.abs(a.data[j + 1] - b.data[j + 1]) + Math.abs(a.data[j + 2] - b.data[j + 2]);
  });
  let best = { x: 0, y: 0, score: -1 };
  for (let y0 = 0; y0 + CROP_H <= a.height; y0 += 8) {
    for (let x0 = 0; x0 + CROP_W <= a.width; x0 += 8) {
      if (outside(x0, y0, CROP_W, CROP_H) > 0) continue;
      const score = difference(x0, y0, CROP_W, CROP_H);
      if (score > best.score) best = { x: x0, y: y0, score };
    }
  }
  if (best.score < 0) throw new Error(`no ${CROP_W}x${CROP_H} window lies inside the model in both pictures`);
  return best;
}

function sideBySide(left, right, window) {
  const out = new PNG({ width: 2 * CROP_W * ZOOM + GAP, height: CROP_H * ZOOM });
  out.data.fill(255);
  for (const [png, offset] of [
    [left, 0],
    [right, CROP_W * ZOOM + GAP],
  ]) {
    for (let y = 0; y < CROP_H * ZOOM; y++) {
      for (let x = 0; x < CROP_W * ZOOM; x++) {
        const from = 4 * ((window.y + Math.floor(y / ZOOM)) * png.width + window.x + Math.floor(x / ZOOM));
        png.data.copy(out.data, 4 * (y * out.width + offset + x), from, from + 4);
      }
    }
  }
  return PNG.sync.write(out);
}

try {
  mkdirSync(resolve(root, 'docs/crops'), { recursive: true });
  for (const model of ['bunny', 'bumpy']) {
    const current = await picture(`model=${model}`);
    let newMethod = current.settings.curvatureMethod;
    if (newMethod === OLD_DEFAULT) {
      newMethod = 'vertex';
      console.log(`the default estimator is still ${OLD_DEFAULT}: the right side shows ${newMethod} instead`);
    }
    const before = await picture(`model=${model}&curvatureMethod=${OLD_DEFAULT}`);
    const after = newMethod === current.settings.curvatureMethod ? current : await picture(`model=${model}&curvatureMethod=${newMethod}`);
    const window = mostDifferentWindow(before.png, after.png);
    const file = resolve(root, `docs/crops/${model}.png`);
    writeFileSync(file, sideBySide(before.png, after.png, window));
    console.log(
      `${file}: ${model}, enhanced Blinn-Phong, left ${OLD_DEFAULT}, right ${newMethod}; canvas pixels x ${window.x}-${window.x + CROP_W}, y ${window.y}-${window.y + CROP_H} (from the top), ${ZOOM}x`,
    );
  }
} finally {
  await browser.close();
  preview?.kill();
}
