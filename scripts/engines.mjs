// The cross-engine smoke tier (docs/engines.md): builds the app once, serves it with vite
// preview on two free ports (the second origin hosts the embed), starts Xvfb when there is no
// display, and runs tests/engines/smoke.mjs in Chromium (the luminance reference), Firefox
// ESR and WebKitGTK. Ends with "N passed, N failed" and a non-zero exit on any failure.
// Usage: node scripts/engines.mjs [--engines=chromium,firefox,webkit] [--no-build]
import { spawn } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { launch, missingBinary } from '../tests/engines/drivers.mjs';
import { runSmoke } from '../tests/engines/smoke.mjs';

const ALL = ['chromium', 'firefox', 'webkit'];
const options = Object.fromEntries(process.argv.slice(2).map((arg) => arg.replace(/^--/, '').split('=')));
const engines = options.engines ? options.engines.split(',') : ALL;
if (engines.some((e) => !ALL.includes(e)) || engines[0] !== 'chromium') {
  console.error(
    `usage: node scripts/engines.mjs [--engines=chromium[,firefox][,webkit]] [--no-build] (Chromium first: it is the reference)`,
  );
  process.exit(2);
}
const outDir = process.env.ENGINES_OUT_DIR ?? 'dist-engines';
const resultsDir = 'test-results/engines';
const started = Date.now();
const children = [];

function start(command, args, extra = {}) {
  const child = spawn(command, args, { stdio: ['ignore', 'pipe', 'pipe'], ...extra });
  let log = '';
  child.stdout.on('data', (chunk) => (log += chunk));
  child.stderr.on('data', (chunk) => (log += chunk));
  child.log = () => log;
  children.push(child);
  return child;
}
function stopAll() {
  for (const child of children) if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
}
process.on('SIGINT', () => (stopAll(), process.exit(130)));
process.on('SIGTERM', () => (stopAll(), process.exit(143)));

function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

async function waitFor(url, ms, child) {
  const until = Date.now() + ms;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`${url}: the server exited: ${child.log().slice(-1000)}`);
    try {
      if ((await fetch(url)).ok) return;
    } catch {}
    if (Date.now() > until) throw new Error(`${url} did not answer in ${ms / 1000} s`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}

function run(command, args) {
  return new Promise((resolve, reject) => {
    const child = start(command, args);
    child.on('exit', (code) =>
      code === 0 ? resolve() : reject(new Error(`${command} ${args.join(' ')} failed:\n${child.log().slice(-3000)}`)),
    );
  });
}

async function serve() {
  const [appPort, hostPort] = [await freePort(), await freePort()];
  const preview = (port) =>
    start('node_modules/.bin/vite', [
      'preview',
      '--outDir',
      outDir,
      '--host',
      '127.0.0.1',
      '--port',
      String(port),
      '--strictPort',
      '--bypass-lock',
    ]);
  const app = preview(appPort),
    host = preview(hostPort);
  await waitFor(`http://127.0.0.1:${appPort}/`, 30_000, app);
  await waitFor(`http://127.0.0.1:${hostPort}/`, 30_000, host);
  return { app: `http://127.0.0.1:${appPort}`, host: `http://127.0.0.1:${hostPort}` };
}

/** Xvfb on a display number it picks itself (-displayfd), unless there is a display already. */
async function display() {
  if (process.env.DISPLAY) return process.env.DISPLAY;
  const xvfb = start('Xvfb', ['-displayfd', '3', '-screen', '0', '1280x1024x24', '-nolisten', 'tcp'], {
    stdio: ['ignore', 'pipe', 'pipe', 'pipe'],
  });
  const number = await new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`Xvfb gave no display in 20 s: ${xvfb.log()}`)), 20_000);
    xvfb.stdio[3].on('data', (chunk) => {
      text += chunk;
      if (text.includes('\n')) {
        clearTimeout(timer);
        resolve(text.trim());
      }
    });
    xvfb.on('exit', (code) => reject(new Error(`Xvfb exited (${code}): ${xvfb.log()}`)));
  });
  return `:${number}`;
}

const lines = [];
const say = (line) => {
  lines.push(line);
  console.log(line);
};

let passed = 0,
  failed = 0,
  skipped = 0;
const summary = {};
try {
  mkdirSync(resultsDir, { recursive: true });
  if (options['no-build'] === undefined) await run('node_modules/.bin/vite', ['build', '--outDir', outDir]);
  say(`built in ${((Date.now() - started) / 1000).toFixed(1)} s`);
  const urls = await serve();
  const needsDisplay = engines.some((e) => e !== 'chromium');
  const env = needsDisplay
    ? { ...process.env, DISPLAY: await display(), LIBGL_ALWAYS_SOFTWARE: '1', WEBKIT_DRIVER_PORT: String(await freePort()) }
    : process.env;
  let reference = null;
  for (const name of engines) {
    const engineStart = Date.now();
    say(`\n${name}`);
    const missing = missingBinary(name);
    if (missing) {
      say(`  FAIL  ${name}: ${missing} is missing (bash scripts/install-engines.sh)`);
      failed++;
      continue;
    }
    let engine;
    try {
      engine = await launch(name, env);
      say(`  ${engine.version}`);
      const { results, lumas, opened } = await runSmoke(engine, {
        appUrl: `${urls.app}/`,
        hostUrl: `${urls.host}/embed-example.html?app=${encodeURIComponent(`${urls.app}/index.html`)}`,
        screenshotDir: resultsDir,
        reference: name === 'chromium' ? null : (reference ?? {}),
      });
      if (name === 'chromium') reference = lumas;
      for (const result of results) {
        if (result.skipped) {
          skipped++;
          say(`  skip  ${result.name}: ${result.skipped}`);
        } else {
          if (result.ok) passed++;
          else failed++;
          say(`  ${result.ok ? 'ok  ' : 'FAIL'}  ${result.name}: ${result.detail}`);
        }
      }
      summary[name] = {
        version: engine.version,
        renderer: opened?.renderer,
        extensions: opened?.extensions,
        byob: opened?.byob,
        lumas,
        seconds: (Date.now() - engineStart) / 1000,
      };
    } catch (error) {
      failed++;
      say(`  FAIL  ${name}: ${error.stack ?? error}`);
    } finally {
      await engine?.close().catch(() => undefined);
    }
    say(`  (${((Date.now() - engineStart) / 1000).toFixed(1)} s)`);
  }
  if (reference) {
    say('\nmean luminance of the model per mode (0-255, default scene)');
    say(['mode', ...engines].join('\t'));
    for (const mode of Object.keys(reference)) say([mode, ...engines.map((e) => summary[e]?.lumas?.[mode]?.toFixed(2) ?? '-')].join('\t'));
  }
} catch (error) {
  failed++;
  say(`FAIL  setting up: ${error.stack ?? error}`);
} finally {
  stopAll();
}
writeFileSync(`${resultsDir}/results.json`, JSON.stringify(summary, null, 2));
writeFileSync(`${resultsDir}/log.txt`, `${lines.join('\n')}\n`);
console.log(`\nengines: ${((Date.now() - started) / 1000).toFixed(1)} s`);
console.log(`${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
process.exit(failed ? 1 : 0);
