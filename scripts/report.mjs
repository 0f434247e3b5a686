// npm run report [-- --sweep tiny|full] [--base-url URL] [--out DIR] [--picture-only] [--scale-only]
// Runs the curvature and picture-quality sweeps (report.html?autorun=<sweep>) in
// software-rendered Chromium and writes DIR/results.json, results.csv, picture-quality.csv,
// index.html and summary.md (DIR defaults to report/). The full sweep also rewrites the
// table in docs/picture-quality.md. The shared scans are read from $MODELS_DIR (default
// /work/shared/models) and served to the page at shared-models/<file>; absent ones are
// skipped with a message naming the folder. --picture-only leaves the analytic surfaces
// out of the curvature sweep (a quicker picture-quality run; the docs table is still
// rewritten). --scale-only runs only the scale section (issue 24; docs/scale.md) and rewrites
// no docs. Without --base-url it builds the app and serves it with vite preview.
import { chromium } from '@playwright/test';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';
import { servedBuild } from './servedBuild.mjs';
import { headlineTable, withHeadline } from './report/readmeHeadline.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const option = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const sweep = option('sweep', 'full');
const outDir = resolve(root, option('out', 'report'));
let baseUrl = option('base-url', null);
if (!['tiny', 'full'].includes(sweep)) throw new Error(`--sweep must be tiny or full, not ${sweep}`);
const pictureOnly = process.argv.includes('--picture-only');
const scaleOnly = process.argv.includes('--scale-only');
const modelsDir = resolve(process.env.MODELS_DIR ?? '/work/shared/models');
const started = Date.now();

const served = await servedBuild(root, 'report', baseUrl);
baseUrl = served.baseUrl;
const { preview } = served;

const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });

await installSettledEvaluate(browser);
try {
  const context = await browser.newContext({ viewport: { width: 1000, height: 900 } });
  // the shared scans, from the models folder (never copied into the repository)
  await context.route('**/shared-models/*', async (route) => {
    const file = decodeURIComponent(new URL(route.request().url()).pathname.split('/').pop());
    const path = resolve(modelsDir, file);
    if (!/^[\w.-]+\.obj$/.test(file) || !existsSync(path)) {
      console.log(`skipped ${file}: not found in ${modelsDir} (set MODELS_DIR to the folder of the scanned models)`);
      return route.fulfill({ status: 404, body: `${file} not found in ${modelsDir}` });
    }
    return route.fulfill({ status: 200, contentType: 'text/plain', body: readFileSync(path) });
  });
  const page = await context.newPage();
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  let lastStatus = '';
  const url = new URL(
    `report.html?autorun=${sweep}&modelsDir=${encodeURIComponent(modelsDir)}${pictureOnly ? '&pictureOnly=1' : ''}${scaleOnly ? '&scaleOnly=1' : ''}`,
    baseUrl,
  ).href;
  console.log(`running the ${sweep} sweep at ${url}`);
  await page.goto(url);
  await page.waitForFunction(() => window.curvatureReport !== undefined);
  for (;;) {
    const state = await page.evaluate(() => ({
      done: window.curvatureReport.done,
      error: window.curvatureReport.error,
      status: document.getElementById('status').textContent,
    }));
    if (state.status !== lastStatus && process.stdout.isTTY) process.stdout.write(`\r${state.status.slice(0, 110).padEnd(110)}`);
    lastStatus = state.status;
    if (state.error) throw new Error(`sweep failed: ${state.error}`);
    if (state.done) break;
    await new Promise((r) => setTimeout(r, 500));
  }
  if (process.stdout.isTTY) process.stdout.write('\n');
  const files = await page.evaluate(() => window.curvatureReport.files());
  mkdirSync(outDir, { recursive: true });
  writeFileSync(resolve(outDir, 'results.json'), files.json);
  writeFileSync(resolve(outDir, 'results.csv'), files.csv);
  writeFileSync(resolve(outDir, 'index.html'), files.html);
  writeFileSync(resolve(outDir, 'summary.md'), files.markdown);
  writeFileSync(resolve(outDir, 'picture-quality.csv'), files.pictureCsv);
  console.log(files.markdown);
  console.log(
    `wrote ${['results.json', 'results.csv', 'picture-quality.csv', 'index.html', 'summary.md'].map((f) => resolve(outDir, f)).join(', ')}`,
  );
  if (sweep === 'full' && !scaleOnly) {
    // docs/picture-quality.md carries the table between its markers
    const docs = resolve(root, 'docs/picture-quality.md');
    const [begin, end] = ['<!-- picture-quality-table:begin (npm run report rewrites this) -->', '<!-- picture-quality-table:end -->'];
    const text = readFileSync(docs, 'utf8');
    const [from, to] = [text.indexOf(begin), text.indexOf(end)];
    if (from < 0 || to < from) throw new Error(`${docs} lacks the markers ${begin} ... ${end}`);
    const command = `npm run report${pictureOnly ? ' -- --picture-only' : ''}`;
    const table = `\n\nMeasured by \`${command}\` on \`${JSON.parse(files.json).renderer}\`, ${new Date().toISOString().slice(0, 10)} (${((Date.now() - started) / 1000).toFixed(0)} s for the whole run).\n\n${files.pictureMarkdown}\n`;
    writeFileSync(docs, text.slice(0, from + begin.length) + table + text.slice(to));
    console.log(`rewrote the table in ${docs}`);
    const readme = resolve(root, 'README.md');
    const note = `Shape-operator (the old default) → **vertex** (the default), measured by \`${command}\` on SwiftShader, ${new Date().toISOString().slice(0, 10)}, 800x600, enhanced Blinn-Phong, default camera; every estimator and the frame times are in [docs/picture-quality.md](docs/picture-quality.md).`;
    writeFileSync(readme, withHeadline(readFileSync(readme, 'utf8'), headlineTable(files.pictureCsv, 'shape-operator', 'vertex'), note));
    console.log(`rewrote the headline table in ${readme}`);
  }
  console.log(`report run took ${((Date.now() - started) / 1000).toFixed(0)} s`);
} finally {
  await browser.close();
  preview?.kill();
}
