/**
 * Exports: the view as a PNG at 1x, 2x and 4x, and the styles x plain | enhanced figure.
 * Each export is saved through the panel's Export folder and caught as a download; the
 * PNG is decoded with pngjs and its text chunks read back.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { PNG } from 'pngjs';
import { readFile } from 'node:fs/promises';
import { writeFileSync } from 'node:fs';
import {
  openApp,
  snapshotPixels,
  compareImages,
  expectCleanConsole,
  canvasScreenshot,
  waitForStillFrame,
  agreementAwayFromEdges,
  type Pixels,
} from './support/appPage.ts';
import { chooseFile } from './support/badInputCorpus.ts';
import { readTextChunks } from '../../src/export/pngText.ts';
import { figureGrid, figureLayout } from '../../src/export/figureLayout.ts';
import type { Settings } from '../../src/settings/Settings.ts';

interface Saved {
  fileName: string;
  /** The confirmations the page showed when the download started (they fade after a few seconds). */
  notices: string[];
  pixels: Pixels;
  text: Record<string, string>;
}

const { version } = JSON.parse(await readFile(new URL('../../package.json', import.meta.url), 'utf8')) as { version: string };

const SAFE_FILE_NAME = /^[a-z0-9][a-z0-9._-]*\.png$/;

async function openExportFolder(page: Page): Promise<void> {
  const title = page.locator('.lil-title', { hasText: /^Export$/ });
  const folder = page.locator('.lil-gui', { has: page.locator(':scope > .lil-title', { hasText: /^Export$/ }) });
  if (await folder.evaluate((element) => element.classList.contains('lil-closed'))) await title.click();
}

/** Picks the scale in the Export folder, presses the button and returns the decoded download. */
async function saveThroughPanel(
  page: Page,
  button: 'save PNG' | 'save figure' | 'save methods figure',
  scale: '1x' | '2x' | '4x',
): Promise<Saved> {
  await openExportFolder(page);
  await page
    .locator('.lil-controller', { has: page.locator('.lil-name', { hasText: /^scale$/ }) })
    .locator('select')
    .selectOption({ label: scale });
  const downloaded = page.waitForEvent('download', { timeout: 110_000 });
  await page.locator('.lil-gui button', { hasText: button }).click();
  const download = await downloaded;
  const notices = await page.locator('.status-notice').allTextContents();
  const bytes = await readFile(await download.path());
  const png = PNG.sync.read(bytes);
  const text = Object.fromEntries(readTextChunks(new Uint8Array(bytes)).map((entry) => [entry.keyword, entry.text]));
  return {
    fileName: download.suggestedFilename(),
    notices,
    pixels: { width: png.width, height: png.height, data: new Uint8Array(png.data) },
    text,
  };
}

/** Each 2 x 2 block averaged (sRGB values as stored, like a plain image resize). */
function halve(image: Pixels): Pixels {
  const width = image.width / 2;
  const height = image.height / 2;
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (const [dx, dy] of [
          [0, 0],
          [1, 0],
          [0, 1],
          [1, 1],
        ])
          sum += image.data[4 * ((2 * y + dy) * image.width + 2 * x + dx) + c];
        data[4 * (y * width + x) + c] = Math.round(sum / 4);
      }
    }
  }
  return { width, height, data };
}

function crop(image: Pixels, x0: number, y0: number, width: number, height: number): Pixels {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++)
    data.set(image.data.subarray(4 * ((y0 + y) * image.width + x0), 4 * ((y0 + y) * image.width + x0 + width)), 4 * y * width);
  return { width, height, data };
}

/** Mean absolute difference over RGB, in 0-255 levels. */
function meanDifference(a: Pixels, b: Pixels): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i += 4)
    sum += Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
  return sum / ((a.data.length / 4) * 3);
}

/** Columns [first, last] of a region holding dark (text) pixels, or null when it holds none. */
function inkColumns(
  image: Pixels,
  x0: number,
  y0: number,
  width: number,
  height: number,
): { first: number; last: number; count: number } | null {
  let first = Infinity;
  let last = -Infinity;
  let count = 0;
  for (let y = y0; y < y0 + height; y++) {
    for (let x = x0; x < x0 + width; x++) {
      const i = 4 * (y * image.width + x);
      if (image.data[i] + image.data[i + 1] + image.data[i + 2] < 3 * 128) {
        count++;
        first = Math.min(first, x);
        last = Math.max(last, x);
      }
    }
  }
  return count > 0 ? { first, last, count } : null;
}

test('PNG at 1x, 2x and 4x: exactly scale x the canvas, rendered at that size; 1x equals the screen (its still frame away from edges), 2x halved equals 1x', async ({
  page,
}) => {
  const log = await openApp(page, 'model=bumpy&mode=enhanced-gooch');
  const canvas = await page.evaluate(() => ({
    width: document.getElementById('viewport')!.clientWidth,
    height: document.getElementById('viewport')!.clientHeight,
  }));
  expect(canvas).toEqual({ width: 800, height: 600 });

  const one = await saveThroughPanel(page, 'save PNG', '1x');
  const two = await saveThroughPanel(page, 'save PNG', '2x');
  const four = await saveThroughPanel(page, 'save PNG', '4x');
  expect([one, two, four].map((s) => [s.pixels.width, s.pixels.height])).toEqual([
    [800, 600],
    [1600, 1200],
    [3200, 2400],
  ]);
  expect([one, two, four].map((s) => s.fileName)).toEqual([
    'gbs_enhanced-gooch_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_1x.png',
    'gbs_enhanced-gooch_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_2x.png',
    'gbs_enhanced-gooch_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_4x.png',
  ]);
  expect(four.notices).toContain('Saved gbs_enhanced-gooch_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_4x.png (3200 × 2400 px).');

  // 1x: the frame the screen shows while the view moves (the same draw, onto the canvas)...
  const drawn = compareImages(one.pixels, await snapshotPixels(page), 2);
  // ...and, once it rests, its supersampled still frame (the canvas itself, overlays
  // hidden): the same away from edges, smoother at them
  await waitForStillFrame(page);
  const screen = agreementAwayFromEdges(one.pixels, await canvasScreenshot(page), 2);
  console.log(
    `1x export vs the 1x frame: max difference ${drawn.maxDifference}, ${(100 * drawn.differingFraction).toFixed(3)} % of pixels differ by > 2; ` +
      `vs the still frame on screen: ${(100 * screen.differing).toFixed(3)} % of ${screen.compared} pixels away from edges differ by > 2`,
  );
  expect(drawn.differingFraction).toBeLessThan(0.001);
  expect(screen.compared).toBeGreaterThan(50_000);
  expect(screen.differing).toBeLessThan(0.001);

  // 2x and 4x are renders at that size, not enlarged copies: halved they match 1x up to
  // antialiasing, and they hold detail 1x cannot (an enlarged copy would halve back exactly
  // and be blocky: each 2x2 block of one colour)
  const halfOfTwo = halve(two.pixels);
  const quarterOfFour = halve(halve(four.pixels));
  const twoVsOne = meanDifference(halfOfTwo, one.pixels);
  const fourVsOne = meanDifference(quarterOfFour, one.pixels);
  const plainVsEnhanced = await page
    .evaluate(() => window.shading.set({ mode: 'gooch' }))
    .then(() => snapshotPixels(page))
    .then((plain) => meanDifference(plain, one.pixels));
  const uniformBlocks = (image: Pixels) => {
    let uniform = 0;
    for (let y = 0; y < image.height; y += 2)
      for (let x = 0; x < image.width; x += 2) {
        const at = (dx: number, dy: number) => 4 * ((y + dy) * image.width + x + dx);
        if ([at(1, 0), at(0, 1), at(1, 1)].every((j) => [0, 1, 2].every((c) => image.data[j + c] === image.data[at(0, 0) + c]))) uniform++;
      }
    return uniform / ((image.width / 2) * (image.height / 2));
  };
  const modelBlocks = uniformBlocks(crop(two.pixels, 500, 200, 600, 800));
  console.log(
    `mean |difference| (0-255): 2x halved vs 1x ${twoVsOne.toFixed(3)}, 4x quartered vs 1x ${fourVsOne.toFixed(3)}, Gooch vs enhanced Gooch ${plainVsEnhanced.toFixed(3)}; uniform 2x2 blocks on the model at 2x: ${(100 * modelBlocks).toFixed(1)} %`,
  );
  expect(twoVsOne).toBeLessThan(1.5);
  expect(fourVsOne).toBeLessThan(1.5);
  expect(plainVsEnhanced, 'the measure tells different pictures apart').toBeGreaterThan(4 * Math.max(twoVsOne, fourVsOne));
  expect(modelBlocks).toBeLessThan(0.5);

  // the app is back at its own size and picture
  expect(await page.evaluate(() => [document.getElementById('viewport') as HTMLCanvasElement].map((c) => [c.width, c.height])[0])).toEqual([
    800, 600,
  ]);
  expectCleanConsole(log);
});

test('comparison layouts export as shown: split, side by side and difference at 1x equal the screen (its still frame away from edges), 2x has twice the size', async ({
  page,
}) => {
  await openApp(page, 'model=torus&mode=enhanced-toon&compare=split&splitPosition=0.4&left.lambdaCurv=0');
  const cases: [string, string][] = [
    ['split', 'gbs_toon-vs-enhanced-toon-split_torus_s4p8-ds1p75-ls2-lc0p08-a2_1x.png'],
    ['side-by-side', 'gbs_toon-vs-enhanced-toon-sbs_torus_s4p8-ds1p75-ls2-lc0p08-a2_1x.png'],
    ['difference', 'gbs_toon-vs-enhanced-toon-diff_torus_s4p8-ds1p75-ls2-lc0p08-a2_1x.png'],
  ];
  const results: { layout: string; fileName: string; differing: number; differingAtRest: number; twoSize: number[]; title: string }[] = [];
  for (const [layout, fileName] of cases) {
    await page.evaluate((compare) => window.shading.set({ compare: compare as Settings['compare'] }), layout);
    const one = await saveThroughPanel(page, 'save PNG', '1x');
    const drawn = await snapshotPixels(page); // the 1x frame, as the screen shows it while the view moves
    await waitForStillFrame(page);
    const atRest = agreementAwayFromEdges(one.pixels, await canvasScreenshot(page), 2);
    const two = await saveThroughPanel(page, 'save PNG', '2x');
    results.push({
      layout,
      fileName: one.fileName === fileName ? 'as expected' : one.fileName,
      differing: compareImages(one.pixels, drawn, 2).differingFraction,
      differingAtRest: atRest.compared > 100_000 ? atRest.differing : NaN,
      twoSize: [two.pixels.width, two.pixels.height],
      title: one.text.Title,
    });
  }
  console.log(
    results
      .map(
        (r) =>
          `${r.layout}: ${(100 * r.differing).toFixed(3)} % differ from the 1x frame, ${(100 * r.differingAtRest).toFixed(3)} % of those away from edges from the still frame`,
      )
      .join('; '),
  );
  expect(results.map((r) => r.fileName)).toEqual(['as expected', 'as expected', 'as expected']);
  expect(results.every((r) => r.differing < 0.001)).toBe(true);
  // (the difference view's thin lines: 2x2 samples find some a 1x pixel's one sample misses,
  // measured 0.1 % of these pixels on the torus; NaN, too few pixels compared, fails too)
  expect(results.every((r) => r.differingAtRest < 0.003)).toBe(true);
  expect(results.map((r) => r.twoSize)).toEqual([
    [1600, 1200],
    [1600, 1200],
    [1600, 1200],
  ]);
  expect(results.map((r) => r.title)).toEqual([
    'Toon | Enhanced toon (split view) on torus',
    'Toon | Enhanced toon (side by side) on torus',
    'Difference Enhanced toon − Toon (luminance × 4) on torus',
  ]);
});

test('the PNG carries the state: its permalink reproduces every setting, its Settings JSON is exact', async ({
  page,
  context,
  baseURL,
}) => {
  await openApp(page);
  await page.evaluate(() =>
    window.shading.set({
      model: 'capsule',
      mode: 'enhanced-toon',
      sigma: 3.5,
      detailSigma: 0.75,
      lambdaSharp: 1.25,
      lambdaCurv: 0.2,
      alpha: 1.5,
      toonQ: 5,
      goochWarm: '#ff8800',
      cameraAzimuth: 33,
      cameraElevation: -12,
      cameraDistance: 3.2,
      lightAzimuth: 100,
      compare: 'side-by-side',
      left: { sigma: 0.5, lambdaCurv: 0 },
    }),
  );
  const state = await page.evaluate(() => window.shading.get());
  const saved = await saveThroughPanel(page, 'save PNG', '1x');
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2')!;
    return String(gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info')!.UNMASKED_RENDERER_WEBGL));
  });

  expect(Object.keys(saved.text)).toEqual([
    'Title',
    'Software',
    'Renderer',
    'Creation Time',
    'Description',
    'Permalink query',
    'Permalink',
    'Settings',
  ]);
  expect(saved.text.Software).toContain(`Geometry-based shading ${version}`);
  expect(saved.text.Renderer).toBe(renderer);
  expect(Math.abs(Date.parse(saved.text['Creation Time']) - Date.now())).toBeLessThan(120_000);
  expect(saved.text.Description).toContain('σ = 3.5 % · σ0 = 0.75 % · λ_sharp = 1.25 · λ_curv = 0.2 · α = 1.5');
  expect(saved.text.Description).toContain('800 × 600 px');
  expect(JSON.parse(saved.text.Settings)).toEqual(state);
  expect(saved.text.Permalink).toBe(`${baseURL}?${saved.text['Permalink query']}`);
  expect(saved.text['Permalink query']).toBe(new URL(page.url()).search.slice(1));
  expect(saved.fileName).toBe('gbs_toon-vs-enhanced-toon-sbs_capsule_s3p5-ds0p75-ls1p25-lc0p2-a1p5_1x.png');

  // a fresh page at the embedded link shows the same state and the same picture
  const reopened = await context.newPage();
  await reopened.goto(saved.text.Permalink);
  await reopened.waitForFunction(() => window.shading !== undefined);
  await reopened.evaluate(() => window.shading.ready());
  expect(await reopened.evaluate(() => window.shading.get())).toEqual(state);
  const picture = compareImages(await snapshotPixels(reopened), saved.pixels, 2);
  expect(picture.differingFraction).toBeLessThan(0.001);
});

test('file names: model, mode, parameters and scale in safe characters, also for a model file named like markup', async ({ page }) => {
  const dialogs: string[] = [];
  page.on('dialog', (dialog) => {
    dialogs.push(dialog.message());
    void dialog.dismiss();
  });
  const log = await openApp(page, 'model=sphere&mode=blinn-phong&lambdaCurv=0.125&lambdaSharp=-0.5&detailSigma=0.5');
  const builtin = await saveThroughPanel(page, 'save PNG', '1x');
  expect(builtin.fileName).toBe('gbs_blinn-phong_sphere_s4p8-ds0p5-lsm0p5-lc0p125-a2_1x.png');

  // a tetrahedron in a file whose name is an HTML injection attempt
  const name = '<img src=x onerror=alert(1)>"; rm -rf ~ #..bunny?.obj';
  const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
  await chooseFile(page, { name, bytes: new TextEncoder().encode(obj) });
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-gooch' }));
  const loaded = await saveThroughPanel(page, 'save PNG', '2x');
  console.log(`file name for the model "${name}": ${loaded.fileName}`);
  expect(loaded.fileName).toMatch(SAFE_FILE_NAME);
  expect(loaded.fileName).toContain('enhanced-gooch');
  expect(loaded.fileName).toContain('img-src-x-onerror-alert-1-rm-rf-bunny');
  expect(loaded.fileName.endsWith('_2x.png')).toBe(true);
  // the name is data in the metadata, and the page made no element of it
  expect(loaded.text.Title).toBe(`Enhanced Gooch on ${name}`);
  expect(loaded.text.Model).toContain('a local file: the permalink does not carry it');
  expect(await page.locator('img[onerror], #app img').count()).toBe(0);
  expect(dialogs).toEqual([]);
  expect(loaded.notices).toContain(`Saved ${loaded.fileName} (1600 × 1200 px).`);
  expectCleanConsole(log);
});

test('figure: Blinn-Phong, toon, Gooch (rows) x plain, enhanced (columns), each cell the direct render of its mode, labelled', async ({
  page,
}) => {
  // the built-in bunny is too coarse for the default sigma (docs/scale.md): 10 % is 1.7 of its edges
  const log = await openApp(page, 'model=bunny&sigma=10&mode=enhanced-gooch&compare=split&cameraAzimuth=20');
  // the state, the address (as a set of parameters; the figure may write it in canonical order) and the history
  const where = () =>
    page.evaluate(() => ({
      settings: window.shading.get(),
      query: [...new URLSearchParams(location.search)]
        .filter(([k]) => k !== 'v')
        .map((p) => p.join('='))
        .sort(),
      history: history.length,
    }));
  const before = await where();
  const figure = await saveThroughPanel(page, 'save figure', '1x');
  const after = await where();
  // the methods figure (its own test below) has its button beside this one
  await expect(page.locator('.lil-gui button', { hasText: 'save methods figure' })).toHaveCount(1);
  expect(after, 'the figure puts the user\u2019s view back, no history entries').toEqual(before);
  expect(figure.fileName).toBe('gbs_figure_bunny_s10-ds1p75-ls2-lc0p08-a2_1x.png');
  expect(figure.text.Title).toBe('Blinn-Phong, toon and Gooch shading, plain and enhanced, on bunny');
  expect(JSON.parse(figure.text.Settings)).toEqual(before.settings);

  // 2 columns and 3 rows of 800 x 600 pictures, with label bands, gaps and a caption line
  const layout = figureLayout(800, 600);
  expect([figure.pixels.width, figure.pixels.height]).toEqual([layout.width, layout.height]);
  expect(figure.pixels.width).toBeGreaterThanOrEqual(2 * 800);
  expect(figure.pixels.height).toBeGreaterThanOrEqual(3 * 600);
  const order = layout.cells.map((c) => `${c.row}${c.column}:${c.mode}`);
  expect(order).toEqual(['00:blinn-phong', '01:enhanced-blinn-phong', '10:toon', '11:enhanced-toon', '20:gooch', '21:enhanced-gooch']);

  // each cell is what the app draws for that mode with the same camera
  const direct: Record<string, Pixels> = {};
  for (const cell of layout.cells) {
    await page.evaluate((mode) => window.shading.set({ mode: mode as Settings['mode'], compare: 'off' }), cell.mode);
    direct[cell.mode] = await snapshotPixels(page);
  }
  const cellPixels = Object.fromEntries(layout.cells.map((c) => [c.mode, crop(figure.pixels, c.x, c.y, c.width, c.height)]));
  const cellVsDirect = layout.cells.map((c) => ({ mode: c.mode, ...compareImages(cellPixels[c.mode], direct[c.mode], 2) }));
  const plainVsEnhanced = [
    ['blinn-phong', 'enhanced-blinn-phong'],
    ['toon', 'enhanced-toon'],
    ['gooch', 'enhanced-gooch'],
  ].map(([a, b]) => meanDifference(cellPixels[a], cellPixels[b]));
  console.log(
    cellVsDirect.map((c) => `${c.mode}: max ${c.maxDifference}`).join(', '),
    `| plain vs enhanced mean |difference|: ${plainVsEnhanced.map((d) => d.toFixed(2)).join(', ')}`,
  );
  expect(cellVsDirect.filter((c) => c.differingFraction >= 0.001)).toEqual([]);
  expect(plainVsEnhanced.every((d) => d > 2)).toBe(true);

  // labels: ink in each band above a picture, wider for "Enhanced ..." than for its plain style; a caption under the grid
  const ink = layout.cells.map((c) => inkColumns(figure.pixels, c.x, c.labelY - layout.fontPx, c.width, c.y - (c.labelY - layout.fontPx)));
  expect(ink.every((i) => i !== null && i.count > 30)).toBe(true);
  for (let row = 0; row < 3; row++)
    expect(ink[2 * row + 1]!.last - ink[2 * row + 1]!.first).toBeGreaterThan(ink[2 * row]!.last - ink[2 * row]!.first + layout.fontPx * 3);
  const captionTop = layout.captionY - layout.fontPx;
  const caption = inkColumns(figure.pixels, 0, captionTop, layout.width, layout.height - captionTop);
  expect(caption!.last - caption!.first).toBeGreaterThan(layout.width / 3);
  expectCleanConsole(log);
});

test('methods figure: plain and enhanced Blinn-Phong and the peers (columns) x bunny, bumpy, wave (rows), each cell the direct render; a loaded file is its one row', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await page.setViewportSize({ width: 400, height: 300 });
  const log = await openApp(page, 'model=bumpy&mode=gooch&cameraAzimuth=20');
  const before = await page.evaluate(() => window.shading.get());
  // through the API: at 400 x 300 the panel starts folded. Meanwhile the page reads what the
  // viewer shows every 5 ms: the figure's cells are requests, so it never shows another mode or model.
  const exported = await page.evaluate(async () => {
    const shown = new Set<string>();
    const watch = setInterval(() => shown.add(`${window.shading.get().model}/${window.shading.get().mode}`), 5);
    const result = await window.shading.exportFigure(1, 'methods');
    clearInterval(watch);
    return { fileName: result.fileName, dataUrl: result.dataUrl, shown: [...shown] };
  });
  expect(exported.shown, 'the viewer kept its model and mode all through the export').toEqual(['bumpy/gooch']);
  const bytes = Buffer.from(exported.dataUrl.replace(/^data:image\/png;base64,/, ''), 'base64');
  const png = PNG.sync.read(bytes);
  const figure = {
    fileName: exported.fileName,
    pixels: { width: png.width, height: png.height, data: new Uint8Array(png.data) },
    text: Object.fromEntries(readTextChunks(new Uint8Array(bytes)).map((entry) => [entry.keyword, entry.text])),
  };
  expect(await page.evaluate(() => window.shading.get()), 'the figure puts the user\u2019s model and mode back').toEqual(before);
  expect(figure.fileName).toBe('gbs_methods_bunny-bumpy-wave_s4p8-ds1p75-ls2-lc0p08-a2_1x.png');
  expect(figure.text.Title).toContain('Radiance scaling');

  const grid = figureGrid('methods');
  const layout = figureLayout(400, 300, grid);
  expect([figure.pixels.width, figure.pixels.height]).toEqual([layout.width, layout.height]);
  expect(layout.cells.map((c) => `${c.row}${c.column}:${c.model}/${c.mode}`)).toEqual(
    ['bunny', 'bumpy', 'wave'].flatMap((model, row) =>
      ['blinn-phong', 'enhanced-blinn-phong', 'radiance-scaling', 'screen-space-cavity', 'exaggerated-shading'].map(
        (mode, column) => `${row}${column}:${model}/${mode}`,
      ),
    ),
  );
  const differences: string[] = [];
  for (const cell of layout.cells) {
    await page.evaluate(({ model, mode }) => window.shading.set({ model, mode, compare: 'off' } as Partial<Settings>), cell);
    const direct = await snapshotPixels(page);
    const inFigure = crop(figure.pixels, cell.x, cell.y, cell.width, cell.height);
    const { maxDifference, differingFraction } = compareImages(inFigure, direct, 2);
    differences.push(`${cell.model}/${cell.mode}: max ${maxDifference}`);
    expect(differingFraction, `${cell.model}/${cell.mode} in the figure is its direct render`).toBeLessThan(0.001);
  }
  console.log(differences.join(', '));
  // each method changes the plain picture on every model (mean |difference| over the cell, background included)
  const changes: string[] = [];
  for (let row = 0; row < 3; row++) {
    const cells = layout.cells.filter((c) => c.row === row);
    const plain = crop(figure.pixels, cells[0].x, cells[0].y, cells[0].width, cells[0].height);
    for (const cell of cells.slice(1)) {
      const change = meanDifference(plain, crop(figure.pixels, cell.x, cell.y, cell.width, cell.height));
      changes.push(`${cell.model}/${cell.mode}: ${change.toFixed(3)}`);
      expect(change, `${cell.model}/${cell.mode} against plain Blinn-Phong`).toBeGreaterThan(0.2);
    }
  }
  console.log(`mean |difference| from plain Blinn-Phong: ${changes.join(', ')}`);
  writeFileSync(test.info().outputPath('methods-figure.png'), bytes);

  // a loaded file: one row, the file's, and the file is still shown afterwards
  const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
  await chooseFile(page, { name: 'tetra.obj', bytes: new TextEncoder().encode(obj) });
  const result = await page.evaluate(async () => {
    const exported = await window.shading.exportFigure(1, 'methods');
    return { fileName: exported.fileName, cells: exported.cells?.map((c) => `${c.row}${c.column}:${c.model ?? 'file'}/${c.mode}`) };
  });
  expect(result.fileName).toBe('gbs_methods_tetra_s4p8-ds1p75-ls2-lc0p08-a2_1x.png');
  expect(result.cells).toEqual(figureGrid('methods', true)[0].map((c, column) => `0${column}:file/${c.mode}`));
  expect(await page.evaluate(() => window.shading.modelInfo()?.triangleCount)).toBe(4);
  const refused = await page.evaluate(() =>
    window.shading.exportFigure(1, 'models' as 'methods').then(
      () => 'resolved',
      (error: Error) => error.message,
    ),
  );
  expect(refused).toBe("exportFigure: unknown kind \"models\"; use 'styles' or 'methods'");
  expectCleanConsole(log);
});

test('a new sigma while the figure is drawn stops it with a message; the view keeps the new sigma and works on', async ({ page }) => {
  const log = await openApp(page, 'model=bumpy&mode=gooch');
  await page.evaluate(() => window.shading.exportPng(1)); // the export modules are loaded
  const figure = page.evaluate(() => window.shading.exportFigure(1, 'methods').then(() => 'finished'));
  await page.evaluate(() => window.shading.set({ sigma: 3 }));
  await expect(figure).rejects.toThrow('the model or its smoothing changed while the figure was being drawn; try again');
  expect(await page.evaluate(() => [window.shading.get().sigma, window.shading.get().mode])).toEqual([3, 'gooch']);
  const after = await snapshotPixels(page);
  expect(
    after.data.some((v, i) => i % 4 !== 3 && v !== after.data[0]),
    'the view still draws',
  ).toBe(true);
  expectCleanConsole(log);
});

test.describe('a GPU with small limits', () => {
  // as a GPU whose largest renderbuffer is 1000 px would report it
  test.beforeEach(async ({ page }) => {
    await page.addInitScript(() => {
      const original = WebGL2RenderingContext.prototype.getParameter;
      WebGL2RenderingContext.prototype.getParameter = function (this: WebGL2RenderingContext, name: number) {
        return name === this.MAX_RENDERBUFFER_SIZE ? 1000 : original.call(this, name);
      };
    });
  });

  test('a 4x export beyond the limit is reduced to it with a message saying so; the app keeps working', async ({ page }) => {
    const log = await openApp(page, 'model=bumpy&mode=enhanced-blinn-phong');
    const picture = await snapshotPixels(page);
    const reduced = await saveThroughPanel(page, 'save PNG', '4x');
    expect(reduced.notices).toEqual([
      "The image was reduced to 1000 × 750 px (asked 3200 × 2400) by the GPU's largest image width (1000 px).",
      'Saved gbs_enhanced-blinn-phong_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_1p25x.png (1000 × 750 px).',
    ]);
    expect([reduced.pixels.width, reduced.pixels.height]).toEqual([1000, 750]);
    expect(reduced.fileName).toBe('gbs_enhanced-blinn-phong_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_1p25x.png');

    // still the same picture on screen, and the next export works
    const afterwards = compareImages(await snapshotPixels(page), picture, 1);
    expect(afterwards.differingFraction).toBeLessThan(0.001);
    const one = await saveThroughPanel(page, 'save PNG', '1x');
    expect([one.pixels.width, one.pixels.height]).toEqual([800, 600]);
    await page.evaluate(() => window.shading.set({ mode: 'toon' }));
    expect(compareImages(await snapshotPixels(page), picture, 1).differingFraction).toBeGreaterThan(0.05);
    expectCleanConsole(log);
  });

  test('the API refuses a scale other than 1, 2 or 4 with a clear message', async ({ page }) => {
    await openApp(page);
    const message = await page.evaluate(() =>
      window.shading.exportPng(3).then(
        () => 'resolved',
        (error: Error) => error.message,
      ),
    );
    expect(message).toBe('the export scale must be 1, 2, 4; got 3');
    const ok = await page.evaluate(async () => {
      const result = await window.shading.exportFigure(1);
      return {
        fileName: result.fileName,
        width: result.width,
        cells: result.cells?.length,
        png: result.dataUrl.startsWith('data:image/png;base64,'),
      };
    });
    expect(ok).toEqual({
      fileName: 'gbs_figure_bumpy_s4p8-ds1p75-ls2-lc0p08-a2_1x.png',
      width: figureLayout(800, 600).width,
      cells: 6,
      png: true,
    });
  });
});
