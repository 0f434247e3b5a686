// Start-up against a floor (issue 14): the app (index.html, default scene) and a bare three.js
// page (floor.html: WebGLRenderer, an 80k-triangle MeshPhongMaterial sphere, drawn once),
// built by the same Vite and served by the same server, timed in the same run, interleaved:
//   cold: a fresh browser context (empty HTTP cache) per load;
//   warm: one context per page, loaded once unmeasured, then reloaded.
// Per load, from navigation start (performance.timeOrigin): the first picture of the model
// (the 'first-model-frame' mark both pages set) and the final frame (the app: window.shading.
// ready() resolving; the floor: its one draw, which is also its first picture).
// Used by scripts/bench.mjs; `node scripts/benchStartup.mjs [--runs N] [--base-url URL] [--stages] [--json FILE]`
// runs this section alone (building and serving the app itself without --base-url), with the
// initial JS against its budget: `--runs 1` is the quickest way to that figure. --stages
// adds where each load's time went (scripts, the app's 'shading: ...' marks, its frames).
import { gzipSync } from 'node:zlib';

// null samples (a page without the mark) are left out; none at all gives NaN
const median = (values) => {
  const known = values.filter((v) => v !== null && v !== undefined).sort((a, b) => a - b);
  return known.length ? known[Math.floor(known.length / 2)] : NaN;
};
const gzipBytes = (buffer) => gzipSync(buffer, { level: 9 }).length;
/** Issue 14: the JS fetched before ready() on the default scene, gzip -9, at most this (kB = 1000 bytes). */
export const INITIAL_JS_BUDGET_GZIP = 160_000;
const VIEWPORT = { width: 1280, height: 800 };

async function firstModelFrame(page) {
  return page.evaluate(() => performance.getEntriesByName('first-model-frame')[0]?.startTime ?? null);
}

/**
 * Where a load's time went, from navigation start (ms): the document, each script (request
 * start to response end), and the app's 'shading: ...' marks and frame measures.
 */
async function loadStages(page) {
  return page.evaluate(() => {
    const stages = {};
    const [navigation] = performance.getEntriesByType('navigation');
    if (navigation) {
      stages['document response'] = [navigation.requestStart, navigation.responseEnd];
      stages['DOMContentLoaded'] = [navigation.domContentLoadedEventStart, navigation.domContentLoadedEventEnd];
    }
    for (const r of performance.getEntriesByType('resource')) {
      const name = r.name
        .split('/')
        .pop()
        .split('?')[0]
        .replace(/-[\w-]{8}\.js$/, '.js');
      if (name.endsWith('.js') || name.endsWith('.css')) stages[`fetch ${name}`] ??= [r.startTime, r.responseEnd];
    }
    for (const e of performance.getEntriesByType('mark'))
      if (e.name.startsWith('shading:') || e.name === 'first-model-frame') stages[e.name] ??= [e.startTime, e.startTime];
    for (const e of performance.getEntriesByType('measure'))
      if (e.name.startsWith('shading: frame')) stages[e.name] ??= [e.startTime, e.startTime + e.duration];
    return stages;
  });
}

/** One load of `page` (already navigating): { firstPictureMs, finalMs } from navigation start, with `stages` if asked. */
async function timeLoad(page, which, stages = false) {
  let load;
  if (which === 'floor') {
    await page.waitForFunction(() => window.floorDone !== undefined, null, { polling: 5, timeout: 120_000 });
    const finalMs = await page.evaluate(() => window.floorDone);
    load = { firstPictureMs: await firstModelFrame(page), finalMs };
  } else {
    await page.waitForFunction(() => window.shading !== undefined, null, { polling: 5, timeout: 120_000 });
    const finalMs = await page.evaluate(async () => {
      await window.shading.ready();
      return performance.now();
    });
    load = { firstPictureMs: await firstModelFrame(page), finalMs };
  }
  if (stages) load.stages = { ...(await loadStages(page)), [which === 'floor' ? 'floor drawn' : 'ready()']: [load.finalMs, load.finalMs] };
  return load;
}

/**
 * Runs `runs` cold and `runs` warm loads of each page, alternating which goes first.
 * Returns per-load samples, their medians, the ratios app / floor, and the JS the first
 * cold app load fetched before ready() (the initial JS).
 */
export async function measureStartup(browser, baseUrl, { runs = 7, onPageError = () => {}, stages = false } = {}) {
  const urls = { floor: new URL('floor.html', baseUrl).href, app: new URL('./', baseUrl).href };
  const samples = { floor: { cold: [], warm: [] }, app: { cold: [], warm: [] } };
  let fetchedJs = null;
  const order = (run) => (run % 2 === 0 ? ['floor', 'app'] : ['app', 'floor']);

  for (let run = 0; run < runs; run++) {
    for (const which of order(run)) {
      const context = await browser.newContext({ viewport: VIEWPORT });
      const page = await context.newPage();
      page.on('pageerror', (error) => onPageError(`${which}: ${error.message}`));
      const fetched = [];
      if (which === 'app' && fetchedJs === null) {
        // every script response, with the time its request started (ms since the epoch):
        // the initial JS is what was requested before ready() resolved, not what happened to
        // arrive before the test saw it resolve (a chunk the page asks for once ready() has
        // resolved is not initial)
        context.on('response', (response) => {
          const path = new URL(response.url()).pathname;
          if (!/\.m?js$/.test(path)) return;
          const requestedAt = response.request().timing().startTime;
          fetched.push(
            response.body().then(
              (b) => ({ url: path, raw: b.length, gzip: gzipBytes(b), requestedAt }),
              () => null,
            ),
          );
        });
      }
      await page.goto(urls[which], { waitUntil: 'commit' });
      const load = await timeLoad(page, which, stages);
      samples[which].cold.push(load);
      if (which === 'app' && fetchedJs === null) {
        const readyAt = (await page.evaluate(() => performance.timeOrigin)) + load.finalMs;
        fetchedJs = (await Promise.all(fetched))
          .filter((f) => f !== null && f.requestedAt <= readyAt)
          .map(({ url, raw, gzip }) => ({ url, raw, gzip }));
      }
      await context.close();
    }
  }

  const warmPages = {};
  for (const which of ['floor', 'app']) {
    const context = await browser.newContext({ viewport: VIEWPORT });
    const page = await context.newPage();
    page.on('pageerror', (error) => onPageError(`${which}: ${error.message}`));
    await page.goto(urls[which], { waitUntil: 'commit' });
    await timeLoad(page, which); // fills the cache; not counted
    warmPages[which] = { context, page };
  }
  for (let run = 0; run < runs; run++) {
    for (const which of order(run)) {
      const { page } = warmPages[which];
      await page.reload({ waitUntil: 'commit' });
      samples[which].warm.push(await timeLoad(page, which, stages));
    }
  }
  for (const { context } of Object.values(warmPages)) await context.close();

  const summary = {};
  for (const temperature of ['cold', 'warm']) {
    const floor = samples.floor[temperature];
    const app = samples.app[temperature];
    const m = (list, key) => median(list.map((s) => s[key]));
    const floorMs = m(floor, 'finalMs');
    summary[temperature] = {
      floorMs,
      appFirstPictureMs: m(app, 'firstPictureMs'),
      appReadyMs: m(app, 'finalMs'),
      firstPictureToFloor: m(app, 'firstPictureMs') / floorMs,
      readyToFloor: m(app, 'finalMs') / floorMs,
      // paired with the floor load next to it (same moment of the shared machine)
      pairedReadyToFloor: median(app.map((s, i) => s.finalMs / floor[i].finalMs)),
    };
  }
  return { runs, viewport: VIEWPORT, samples, summary, fetchedJs };
}

/** Median start and end of every stage (loadStages) over the loads, in order of the median start. */
export function printStages(result, log = console.log) {
  for (const which of ['floor', 'app'])
    for (const t of ['cold', 'warm']) {
      const loads = result.samples[which][t].filter((s) => s.stages);
      if (!loads.length) continue;
      const names = [...new Set(loads.flatMap((s) => Object.keys(s.stages)))];
      const rows = names.map((name) => {
        const known = loads.filter((s) => s.stages[name]);
        return {
          name,
          n: known.length,
          start: median(known.map((s) => s.stages[name][0])),
          end: median(known.map((s) => s.stages[name][1])),
        };
      });
      log(`\n### ${which}, ${t}: stages from navigation start, median of ${loads.length} loads (ms)`);
      for (const r of rows.sort((a, b) => a.start - b.start))
        log(
          `  ${r.name.padEnd(58)} ${r.start.toFixed(0).padStart(6)} ${r.end !== r.start ? `-> ${r.end.toFixed(0).padStart(6)}` : ''}${r.n < loads.length ? ` (${r.n} of ${loads.length} loads)` : ''}`,
        );
    }
}

export function printStartup(result, log = console.log) {
  const r = (x) => (x === null || x === undefined || Number.isNaN(x) ? 'n/a' : x.toFixed(0));
  log(
    `\n## Start-up against the floor (floor.html: bare three.js, 80k-triangle Phong sphere drawn once), ${result.viewport.width}x${result.viewport.height}`,
  );
  log(
    `navigation start to: the first picture of the model ('first-model-frame' mark) and the final frame (app: window.shading.ready(); floor: its one draw)`,
  );
  log(`median of ${result.runs} interleaved loads each; cold: a fresh browser context (empty cache) per load; warm: reload`);
  log('              floor ms   app first picture ms  x floor   app ready() ms  x floor  (paired x floor)');
  for (const t of ['cold', 'warm']) {
    const s = result.summary[t];
    log(
      `${t.padEnd(12)} ${r(s.floorMs).padStart(9)}   ${r(s.appFirstPictureMs).padStart(20)}  ${s.firstPictureToFloor.toFixed(2).padStart(7)}   ${r(s.appReadyMs).padStart(14)}  ${s.readyToFloor.toFixed(2).padStart(7)}  (${s.pairedReadyToFloor.toFixed(2)})`,
    );
  }
  for (const t of ['cold', 'warm']) {
    log(
      `  ${t} samples: floor [${result.samples.floor[t].map((s) => r(s.finalMs)).join(', ')}]; app first picture [${result.samples.app[t].map((s) => r(s.firstPictureMs)).join(', ')}]; app ready [${result.samples.app[t].map((s) => r(s.finalMs)).join(', ')}]`,
    );
  }
}

/** The issue's targets: first picture <= 1.0x the floor, ready() <= 1.1x, warm and cold. */
export function startupTargets(result) {
  const targets = [];
  for (const t of ['cold', 'warm']) {
    const s = result.summary[t];
    targets.push({
      name: `start-up ${t}: first picture <= 1.0x the bare three.js floor`,
      measured: `${s.firstPictureToFloor.toFixed(2)}x (${s.appFirstPictureMs.toFixed(0)} vs ${s.floorMs.toFixed(0)} ms, median of ${result.runs})`,
      pass: s.firstPictureToFloor <= 1.0,
    });
    targets.push({
      name: `start-up ${t}: ready() <= 1.1x the floor`,
      measured: `${s.readyToFloor.toFixed(2)}x (${s.appReadyMs.toFixed(0)} vs ${s.floorMs.toFixed(0)} ms)`,
      pass: s.readyToFloor <= 1.1,
    });
  }
  return targets;
}

// ---------- alone: node scripts/benchStartup.mjs [--runs N] [--base-url URL] ----------
import { pathToFileURL, fileURLToPath } from 'node:url';
if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const { chromium } = await import('@playwright/test');
  const { dirname, resolve } = await import('node:path');
  const { chromiumPath, swiftShaderArgs } = await import('./chromium.mjs');
  const { installSettledEvaluate } = await import('./settledEvaluate.mjs');
  const { servedBuild, BENCH_SERVE } = await import('./servedBuild.mjs');
  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const argv = process.argv.slice(2);
  const option = (name, fallback) => (argv.includes(`--${name}`) ? argv[argv.indexOf(`--${name}`) + 1] : fallback);
  const { baseUrl, preview } = await servedBuild(root, 'bench-startup', option('base-url', null), BENCH_SERVE);
  const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
  await installSettledEvaluate(browser);
  const errors = [];
  try {
    const stages = argv.includes('--stages');
    const result = await measureStartup(browser, baseUrl, { runs: Number(option('runs', 7)), onPageError: (m) => errors.push(m), stages });
    printStartup(result);
    if (stages) printStages(result);
    const json = option('json', null);
    if (json) (await import('node:fs')).writeFileSync(json, JSON.stringify(result, null, 1));
    const gzip = result.fetchedJs.reduce((s, f) => s + f.gzip, 0);
    console.log(
      `initial JS (fetched before ready(), first cold app load): ${(gzip / 1000).toFixed(1)} kB gzip in ${result.fetchedJs.length} files`,
    );
    for (const f of result.fetchedJs) console.log(`  ${f.url.padEnd(46)} ${(f.gzip / 1000).toFixed(1).padStart(7)} kB gz`);
    console.log(
      `| initial JS of the default scene <= ${INITIAL_JS_BUDGET_GZIP / 1000} kB gzip | ${(gzip / 1000).toFixed(1)} kB | ${gzip <= INITIAL_JS_BUDGET_GZIP ? 'pass' : 'FAIL'} |`,
    );
    for (const t of startupTargets(result)) console.log(`| ${t.name} | ${t.measured} | ${t.pass ? 'pass' : 'FAIL'} |`);
    if (errors.length) console.log(`page errors: ${errors.join(' | ')}`);
  } finally {
    await browser.close();
    preview?.kill();
  }
}
