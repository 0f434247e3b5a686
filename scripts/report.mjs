// npm run report [-- --sweep tiny|full] [--base-url URL] [--out DIR]
// Runs the curvature sweep (report.html?autorun=<sweep>) in software-rendered Chromium and
// writes DIR/results.json, results.csv, index.html and summary.md (DIR defaults to report/).
// Without --base-url it builds the app and serves it with vite preview on a free port.
import { chromium } from '@playwright/test';
import { spawn, execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const option = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const sweep = option('sweep', 'full');
const outDir = resolve(root, option('out', 'report'));
let baseUrl = option('base-url', null);
if (!['tiny', 'full'].includes(sweep)) throw new Error(`--sweep must be tiny or full, not ${sweep}`);

const freePort = () =>
  new Promise((resolvePort) => {
    const server = createServer().listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolvePort(port));
    });
  });

let preview = null;
if (!baseUrl) {
  const buildDir = resolve(root, 'node_modules/.cache/report-dist');
  execFileSync(resolve(root, 'node_modules/.bin/vite'), ['build', '--outDir', buildDir, '--emptyOutDir', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  const port = await freePort();
  preview = spawn(resolve(root, 'node_modules/.bin/vite'), ['preview', '--outDir', buildDir, '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'], { cwd: root, stdio: 'ignore' });
  baseUrl = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(baseUrl)).ok) break;
    } catch {}
    await new Promise((r) => setTimeout(r, 100));
  }
}

const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  let lastStatus = '';
  const url = new URL(`report.html?autorun=${sweep}`, baseUrl).href;
  console.log(`running the ${sweep} sweep at ${url}`);
  await page.goto(url);
  await page.waitForFunction(() => window.curvatureReport !== undefined);
  for (;;) {
    const state = await page.evaluate(() => ({ done: window.curvatureReport.done, error: window.curvatureReport.error, status: document.getElementById('status').textContent }));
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
  console.log(files.markdown);
  console.log(`wrote ${['results.json', 'results.csv', 'index.html', 'summary.md'].map((f) => resolve(outDir, f)).join(', ')}`);
} finally {
  await browser.close();
  preview?.kill();
}
