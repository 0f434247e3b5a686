// npm run figures:lesson [-- --base-url URL] [--tessellations 2500,10000,...]
// The curvature lesson's figure (src/lessons/builtin/curvature.json, its last step): runs the
// report's curvature sweep (src/report/sweep.ts) on the sphere at 800x600 for each
// mean-curvature estimator and tessellation, in software-rendered Chromium, and writes
//   public/lessons/curvature-error-time.svg  error against frame time, log-log, Pareto front,
//     with the date, the renderer and the sweep's size in the figure
//   public/lessons/curvature-error-time.csv  the measured rows (the report's CSV)
// and rewrites the figure's alt text and caption in src/lessons/builtin/curvature.json from
// the same rows (which estimator is most accurate, how fast, on what and when).
// Measured, never drawn by hand: rerun it after a change to an estimator. Without --base-url
// it builds the app and serves it with vite preview on a free port.
import { chromium } from '@playwright/test';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { servedBuild } from './servedBuild.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const option = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const SURFACE = 'sphere';
const SIZE = [800, 600];
const tessellations = option('tessellations', '2500,10000,40000,160000').split(',').map(Number);
if (tessellations.some((t) => !Number.isInteger(t) || t <= 0))
  throw new Error('--tessellations must be a list of triangle counts, e.g. 2500,10000');
// the report's estimators but `seed`, the original code's curvature, which is no mean-curvature estimate (docs/benchmarks.md)
const ESTIMATORS = ['vertex', 'vertex-exact', 'shape-operator', 'hessian'];
const SWEEP = { surfaces: [SURFACE], tessellations, resolutions: [SIZE], estimators: ESTIMATORS };
const command = `npm run figures:lesson${option('tessellations', null) ? ` -- --tessellations ${tessellations.join(',')}` : ''}`;
const outDir = resolve(root, 'public/lessons');
const LESSON = resolve(root, 'src/lessons/builtin/curvature.json');
const FIGURE = 'lessons/curvature-error-time.svg';

const percent = (value) => `${+(100 * value).toPrecision(2)} %`;
const ms = (value) => `${+value.toPrecision(2)} ms`;
const thousands = (triangles) => `${triangles < 10_000 ? +(triangles / 1000).toFixed(1) : Math.round(triangles / 1000)}k`;

/** The figure's alt text and caption, both from the measured rows. */
function describe(result) {
  const rows = result.rows;
  const most = Math.max(...rows.map((row) => row.triangles));
  const largest = rows
    .filter((row) => row.triangles === most)
    .sort((a, b) => a.error.awayFromSilhouette.median - b.error.awayFromSilhouette.median);
  const range = `${thousands(Math.min(...rows.map((row) => row.triangles)))} to ${thousands(most)} triangles`;
  const alt =
    `Log-log plot of the median curvature error against the frame time of ${largest.length} estimators on a sphere at ${SIZE.join('x')}, ${range}. ` +
    `At ${thousands(most)} triangles, from most to least accurate: ` +
    largest.map((row) => `${row.estimator} ${percent(row.error.awayFromSilhouette.median)} in ${ms(row.frameMilliseconds)}`).join(', ') +
    '.';
  // the figure has the whole renderer string; the caption names it as students know it, and stays short enough to sit under the figure
  const renderer = /swiftshader/i.test(result.renderer) ? 'SwiftShader (software rendering, no GPU; a GPU is far faster)' : result.renderer;
  const caption =
    `Measured by ${command} on ${result.date.slice(0, 10)} on ${renderer}: the sphere at ${SIZE.join('x')}, ${range}, ` +
    `${ESTIMATORS.length} estimators, ${result.config.frames} frames each. Dashed: the Pareto front.`;
  return { alt, caption };
}

/** Rewrites the figure of the lesson step that shows FIGURE: its src, alt and caption, formatted as Prettier would. */
function rewriteLesson({ alt, caption }) {
  const text = readFileSync(LESSON, 'utf8');
  const source = JSON.stringify(FIGURE).replaceAll('.', '\\.'); // the path's only special character
  const block = new RegExp(`( *)"figure": \\{[^{}]*"src": ${source}[^{}]*\\}`);
  const match = block.exec(text);
  if (!match) throw new Error(`${LESSON} has no figure with "src": "${FIGURE}"`);
  const indent = match[1];
  const field = (key, value) => `${indent}  "${key}": ${JSON.stringify(value)}`;
  const figure = `${indent}"figure": {\n${[field('src', FIGURE), field('alt', alt), field('caption', caption)].join(',\n')}\n${indent}}`;
  writeFileSync(LESSON, text.slice(0, match.index) + figure + text.slice(match.index + match[0].length));
}
const started = Date.now();
let baseUrl = option('base-url', null);

const served = await servedBuild(root, 'lesson-figure', baseUrl);
baseUrl = served.baseUrl;
const { preview } = served;

const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
await installSettledEvaluate(browser);
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await page.goto(new URL('report.html', baseUrl).href);
  await page.waitForFunction(() => window.curvatureReport !== undefined);
  console.log(`sweep: ${SURFACE} x ${tessellations.join(', ')} triangles x ${SIZE.join('x')} x ${ESTIMATORS.join(', ')}`);
  const { svg, csv, result } = await page.evaluate(
    ([sweep, surface, size, name]) => window.curvatureReport.lessonFigure(sweep, surface, size, name),
    [SWEEP, SURFACE, SIZE, command],
  );
  mkdirSync(outDir, { recursive: true });
  writeFileSync(resolve(outDir, 'curvature-error-time.svg'), svg);
  writeFileSync(resolve(outDir, 'curvature-error-time.csv'), csv);
  const description = describe(result);
  rewriteLesson(description);
  for (const row of result.rows)
    console.log(
      `${row.estimator.padEnd(15)} ${String(row.triangles).padStart(7)} triangles  ${row.frameMilliseconds.toPrecision(3).padStart(7)} ms  median error ${(100 * row.error.awayFromSilhouette.median).toPrecision(3)} %`,
    );
  console.log(
    `on ${result.renderer}; the sweep took ${result.seconds.toFixed(0)} s, the whole run ${((Date.now() - started) / 1000).toFixed(0)} s`,
  );
  console.log(`alt: ${description.alt}\ncaption: ${description.caption}`);
  console.log(
    `wrote ${resolve(outDir, 'curvature-error-time.svg')} and curvature-error-time.csv, rewrote the figure's alt text and caption in ${LESSON}`,
  );
} finally {
  await browser.close();
  preview?.kill();
}
