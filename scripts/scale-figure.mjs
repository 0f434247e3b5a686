// npm run figures:scale [-- --base-url URL]
// The figures of issue 24, point 6 (docs/scale.md), in enhanced Blinn-Phong with the default
// camera, drawn at 800x600 and cut to the model, each with a 3x crop (nearest neighbour):
//   docs/scale/wave-tessellations.png  the wave at 2.5k, 40k and 640k triangles: sigma 2 mean
//     edge lengths (the unit before issue 24, through an old-format link ?v=1&sigma=2, which the
//     app converts for each mesh) above the default sigma
//   docs/scale/noisy-wave.png  the wave at 160k triangles with 0.1 % noise: plain Blinn-Phong,
//     enhanced without the detail floor (detailSigma 0), enhanced with the default floor (or
//     with each of FLOORS where the default is 0)
// The labels give each wave picture's E (mean |L_enhanced - L_plain|, the report's measure at 400x300).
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
const [WIDTH, HEIGHT] = [800, 600];
const ZOOM = 3;
const NOISE = { surface: 'wave', tessellation: 160_000, amplitudePercent: 0.1, seed: 1, detailSigmas: [] };
// the detail floors shown where the default has none (per cent of the radius)
const FLOORS = [0.5, 1];

const served = await servedBuild(root, 'scale-figure', baseUrl);
baseUrl = served.baseUrl;
const { preview } = served;

const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
await installSettledEvaluate(browser);

/** The app's canvas for a link query, with the settings and mesh facts it showed. */
async function linkPicture(query) {
  const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await page.goto(new URL(`./?embed=1&${query}`, baseUrl).href);
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  const shown = await page.evaluate(async () => ({
    settings: window.shading.get(),
    info: window.shading.modelInfo(),
    png: await window.shading.snapshot(),
  }));
  await page.close();
  return shown;
}

/**
 * Lays out rows of pictures in a 2D canvas: each picture cut to the model's bounding box
 * (the union over the figure), at 1x, with a 3x crop (nearest neighbour) of its middle third
 * below; a row's label above it.
 */
async function compose(rows, title) {
  const page = await browser.newPage();
  const png = await page.evaluate(
    async ({ rows, title, zoom }) => {
      const load = (src) =>
        new Promise((done, fail) => {
          const image = new window.Image();
          image.onload = () => done(image);
          image.onerror = fail;
          image.src = src;
        });
      const images = [];
      for (const row of rows) for (const cell of row.cells) images.push(await load(cell.png));
      // the model's box: pixels unlike the top-left (background) pixel, in any picture
      const box = { x0: Infinity, y0: Infinity, x1: -1, y1: -1 };
      for (const image of images) {
        const scratch = document.createElement('canvas');
        [scratch.width, scratch.height] = [image.width, image.height];
        const c = scratch.getContext('2d');
        c.drawImage(image, 0, 0);
        const d = c.getImageData(0, 0, image.width, image.height).data;
        for (let y = 0; y < image.height; y++) {
          for (let x = 0; x < image.width; x++) {
            const j = 4 * (y * image.width + x);
            if (Math.abs(d[j] - d[0]) + Math.abs(d[j + 1] - d[1]) + Math.abs(d[j + 2] - d[2]) <= 6) continue;
            box.x0 = Math.min(box.x0, x);
            box.y0 = Math.min(box.y0, y);
            box.x1 = Math.max(box.x1, x);
            box.y1 = Math.max(box.y1, y);
          }
        }
      }
      const [w, h] = [box.x1 - box.x0 + 9, box.y1 - box.y0 + 9];
      const [x0, y0] = [box.x0 - 4, box.y0 - 4];
      const crop = { x: x0 + Math.round(w / 3), y: y0 + Math.round(h / 3), w: Math.round(w / zoom), h: Math.round(h / zoom) };
      const [gap, labelH, cellLabelH] = [8, 22, 18];
      const columns = Math.max(...rows.map((r) => r.cells.length));
      const canvas = document.createElement('canvas');
      canvas.width = columns * (w + gap) - gap;
      canvas.height = 30 + rows.length * (labelH + cellLabelH + 2 * h + 2 * gap);
      const ctx = canvas.getContext('2d');
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      ctx.fillStyle = '#000';
      ctx.font = 'bold 15px sans-serif';
      ctx.fillText(title, 4, 20);
      let y = 30;
      let k = 0;
      for (const row of rows) {
        ctx.fillStyle = '#000';
        ctx.font = 'bold 13px sans-serif';
        ctx.fillText(row.label, 2, y + 16);
        ctx.font = '13px sans-serif';
        let x = 0;
        for (const cell of row.cells) {
          const image = images[k++];
          ctx.fillStyle = '#000';
          ctx.fillText(cell.label, x + 2, y + labelH + 13);
          const top = y + labelH + cellLabelH;
          ctx.imageSmoothingEnabled = false;
          ctx.drawImage(image, x0, y0, w, h, x, top, w, h);
          ctx.strokeStyle = '#f0f';
          ctx.strokeRect(x + crop.x - x0 + 0.5, top + crop.y - y0 + 0.5, crop.w, crop.h);
          ctx.drawImage(image, crop.x, crop.y, crop.w, crop.h, x, top + h + gap, crop.w * zoom, crop.h * zoom);
          x += w + gap;
        }
        y += labelH + cellLabelH + 2 * h + 2 * gap;
      }
      return canvas.toDataURL('image/png');
    },
    { rows, title, zoom: ZOOM },
  );
  await page.close();
  // RGB at deflate level 9: a third smaller than the canvas's RGBA
  return PNG.sync.write(PNG.sync.read(Buffer.from(png.split(',')[1], 'base64')), { colorType: 2, inputHasAlpha: true, deflateLevel: 9 });
}

const sigmaLabel = (settings, info) =>
  `sigma ${settings.sigma.toFixed(2)} % of r (${((settings.sigma * info.radius) / 100 / info.meanEdgeLength).toFixed(2)} edges)`;

try {
  mkdirSync(resolve(root, 'docs/scale'), { recursive: true });
  const report = await browser.newPage({ viewport: { width: 1000, height: 900 }, deviceScaleFactor: 1 });
  report.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await report.goto(new URL('report.html', baseUrl).href);
  await report.waitForFunction(() => window.curvatureReport !== undefined);
  const tessellations = [2_500, 40_000, 640_000];
  const rows = [];
  for (const [label, extra] of [
    ['sigma 2 mean edge lengths (before issue 24; link ?v=1&sigma=2)', '&v=1&sigma=2'],
    ['the default sigma', ''],
  ]) {
    const cells = [];
    let floorLabel = '';
    for (const t of tessellations) {
      const shown = await linkPicture(`model=wave&tessellation=${t}&mode=enhanced-blinn-phong${extra}`);
      // E of the same state (the sigma the link was converted to, its floor), by the report's code
      const { e } = await report.evaluate(
        ([p]) => window.curvatureReport.strength(p, 400, 300),
        [{ model: 'wave', tessellation: t, sigma: shown.settings.sigma, detailSigma: shown.settings.detailSigma }],
      );
      const label = `${shown.info.triangleCount} triangles, ${sigmaLabel(shown.settings, shown.info)}, E ${e.toFixed(4)}`;
      if (shown.settings.detailSigma > 0) floorLabel = ` (detail floor ${shown.settings.detailSigma} %)`;
      console.log(`wave ${t}${extra}: ${label}`);
      cells.push({ png: shown.png, label });
    }
    rows.push({ label: label + floorLabel, cells });
  }
  const wave = resolve(root, 'docs/scale/wave-tessellations.png');
  writeFileSync(
    wave,
    await compose(rows, 'Enhanced Blinn-Phong on the wave at 2.5k, 40k and 640k triangles, each with its middle third at 3x'),
  );
  console.log(`wrote ${wave}`);

  const noisyCells = [];
  // without the floor against the default floor, or against FLOORS where the default has none
  const defaultFloor = await report.evaluate(() => window.curvatureReport.picture({}, 8, 6).then((p) => p.settings.detailSigma));
  if (typeof defaultFloor !== 'number') throw new Error('this build has no detailSigma setting');
  const floors = defaultFloor > 0 ? [0, defaultFloor] : [0, ...FLOORS];
  const cases = [
    ['plain Blinn-Phong', { mode: 'blinn-phong' }],
    ...floors.map((floor) => [
      `enhanced, detailSigma ${floor} %${floor === 0 ? ' (no floor)' : ''}${floor === defaultFloor ? ', the default' : ''}`,
      { mode: 'enhanced-blinn-phong', detailSigma: floor },
    ]),
  ];
  for (const [label, patch] of cases) {
    const shown = await report.evaluate(([p, w, h, n]) => window.curvatureReport.picture(p, w, h, n), [patch, WIDTH, HEIGHT, NOISE]);
    console.log(`noisy wave, ${label}: ${shown.mesh.triangles} triangles, detailSigma ${shown.settings.detailSigma}`);
    noisyCells.push({ png: shown.png, label });
  }
  const noisy = resolve(root, 'docs/scale/noisy-wave.png');
  writeFileSync(
    noisy,
    await compose(
      [{ label: 'one noisy mesh, default settings; the enhanced pictures differ only in detailSigma', cells: noisyCells }],
      `The wave at 160k triangles, noise of ${NOISE.amplitudePercent} % of the radius along the normals`,
    ),
  );
  console.log(`wrote ${noisy}`);
} finally {
  await browser.close();
  preview?.kill();
}
