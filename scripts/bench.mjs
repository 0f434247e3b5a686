// npm run bench [-- --quick] [--frames-only] [--repetitions N] [--base-url URL] [--dist DIR] [--out DIR] [--no-readme]
// Leave-out-what-a-scene-does-not-need benchmark (issue 7, section 5), all measured in this
// run and printed side by side:
//   frame time per mode and per curvature estimator, as ratios to a flat-colour floor and to
//   plain Blinn-Phong, fill-bound and vertex-bound (bench.html drives ShadingApp);
//   each shader variant's source length and compile time; start-up cold and warm; bundle
//   sizes and the default scene's initial JS against three.js alone; smoothed-normal
//   throughput against three's computeVertexNormals (Node); the per-vertex curvature
//   precompute against the algorithm of three's webgl_materials_curvature example, and the
//   Worker time per sigma change (Node, issue 11); idle cost of render-on-demand; a 2M-triangle
//   binary PLY from file to drawn model against three's own path, and its peak memory (issue 14).
// --frames-only: only the fill-bound frame times of the floor, plain and enhanced Blinn-Phong
// (default estimator and shape-operator), printed with the cost target; writes no results.json (a quick A/B).
// --modes a,b adds those modes' rows to --frames-only.
// Writes OUT/results.json (OUT defaults to bench-results/); a full run (not --quick, not
// --no-readme) also rewrites the measured speed and size in the README and docs/benchmarks.md
// (scripts/benchHeadline.mjs). Without --base-url it builds
// the app and serves it with vite preview on a free port. --dist names the built folder
// the server serves (for bundle sizes); without it the app is built into a cache folder.
// Scanned model: $MODELS_DIR/armadillo.obj, else ../shared/models/armadillo.obj.
import { chromium } from '@playwright/test';
import { build } from 'vite';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { cpus } from 'node:os';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';
import { MODE_IDS } from './modeIds.mjs';
import { BENCH_SERVE, buildApp, cacheDist, previewDir } from './servedBuild.mjs';
import { INITIAL_JS_BUDGET_GZIP, measureStartup, printStartup, startupTargets } from './benchStartup.mjs';
import { measureUploads, printUploads, uploadTargets } from './benchUploads.mjs';
import { measureBigMesh, printBigMesh, bigMeshTargets } from './benchBigMesh.mjs';
import { withBenchHeadline, withBenchTargets } from './benchHeadline.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const argv = process.argv.slice(2);
const option = (name, fallback) => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 ? argv[i + 1] : fallback;
};
const quick = argv.includes('--quick');
const framesOnly = argv.includes('--frames-only');
// --modes a,b (with --frames-only): those modes' rows too, e.g. a peer method just added
const extraModes = option('modes', '')
  .split(',')
  .filter((mode) => MODE_IDS.includes(mode));
const outDir = resolve(root, option('out', 'bench-results'));
let baseUrl = option('base-url', null);
let distDir = option('dist', null) && resolve(root, option('dist', null));
const modelsDir = resolve(root, process.env.MODELS_DIR ?? '../shared/models');
const armadilloPath = join(modelsDir, 'armadillo.obj');

const base = quick
  ? {
      fill: { width: 960, height: 540 },
      vertex: { width: 800, height: 600 },
      repetitions: 2,
      frames: 3,
      compileRepetitions: 2,
      startupRuns: 1,
      idleSeconds: 1,
      torus: [500, 250],
      normalRepetitions: 3,
      curvatureRepetitions: 5,
      scaleSegments: 250,
      scaleRepetitions: 1,
    }
  : {
      fill: { width: 1920, height: 1080 },
      vertex: { width: 800, height: 600 },
      repetitions: 5,
      frames: 7,
      compileRepetitions: 5,
      startupRuns: 7,
      idleSeconds: 2,
      torus: [1000, 500],
      normalRepetitions: 7,
      curvatureRepetitions: 7,
      scaleSegments: 1000,
      scaleRepetitions: 3,
    };
// --repetitions N: more interleaved repetitions of the frame-time cases (less noise on a shared machine)
const P = { ...base, repetitions: Number(option('repetitions', base.repetitions)) };
const FILL_SCENE = { model: 'sphere', tessellation: 10_000 };
const KB = 1000; // kB as Vite prints them
const MODES = MODE_IDS;
// the first is the default (src/settings/presets.ts): the modes are timed with it
const ESTIMATORS = ['vertex', 'shape-operator', 'hessian', 'vertex-exact', 'seed'];

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const log = (...args) => console.log(...args);
const note = (text) => process.stderr.write(`[bench] ${text}\n`);
const fmt = (n, digits = 2, width = 8) => (n === null || n === undefined || Number.isNaN(n) ? 'n/a' : n.toFixed(digits)).padStart(width);
const kb = (bytes) => `${(bytes / KB).toFixed(1)} kB`;
const results = {
  date: new Date().toISOString(),
  quick,
  parameters: { ...P, fillScene: FILL_SCENE },
  machine: { cpus: cpus().length, cpu: cpus()[0]?.model, node: process.version },
};
const startedAt = performance.now();

// ---------- build and serve ----------
if (!distDir) {
  distDir = cacheDist(root, 'bench');
  note(`building the app into ${relative(root, distDir)}`);
  buildApp(root, distDir, BENCH_SERVE);
}
let preview = null;
if (!baseUrl) ({ baseUrl, preview } = await previewDir(root, distDir, BENCH_SERVE));

// ---------- bundle sizes (Node, from the built files) ----------
function walk(dir) {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? walk(path) : [path];
  });
}
const gzipBytes = (buffer) => gzipSync(buffer, { level: 9 }).length;
/** JS files reachable by name from the folder's .html pages (leaves out stale chunks of older builds). */
function referencedJs(dir) {
  const files = walk(dir).filter((f) => f.endsWith('.js'));
  const byName = new Map(files.map((f) => [f.split('/').pop(), f]));
  const reached = new Set();
  const queue = readdirSync(dir)
    .filter((f) => f.endsWith('.html'))
    .map((f) => join(dir, f));
  while (queue.length) {
    const text = readFileSync(queue.pop(), 'utf8');
    for (const m of text.matchAll(/[\w.-]+\.js\b/g)) {
      const file = byName.get(m[0]);
      if (file && !reached.has(file)) {
        reached.add(file);
        queue.push(file);
      }
    }
  }
  return reached;
}
function chunkSizes(dir, all = false) {
  const reached = all ? null : referencedJs(dir);
  return walk(dir)
    .filter((f) => f.endsWith('.js') && (all || reached.has(f)))
    .map((f) => {
      const bytes = readFileSync(f);
      return { file: relative(dir, f), raw: bytes.length, gzip: gzipBytes(bytes) };
    })
    .sort((a, b) => b.gzip - a.gzip);
}
/** What index.html loads statically: its module scripts, modulepreloads and their static imports. */
function staticInitialJs(dir) {
  const html = readFileSync(join(dir, 'index.html'), 'utf8');
  const entries = [
    ...[...html.matchAll(/<script[^>]*type="module"[^>]*src="([^"]+)"/g)].map((m) => m[1]),
    ...[...html.matchAll(/<link[^>]*rel="modulepreload"[^>]*href="([^"]+)"/g)].map((m) => m[1]),
  ];
  const seen = new Set();
  const queue = entries.map((e) => resolve(dir, e.replace(/^\//, '')));
  while (queue.length) {
    const file = queue.pop();
    if (seen.has(file) || !existsSync(file)) continue;
    seen.add(file);
    const code = readFileSync(file, 'utf8');
    for (const m of code.matchAll(/\b(?:import|export)\s*(?:[\w$*{}\s,]*?\s*from\s*)?["'](\.{1,2}\/[^"']+\.js)["']/g))
      queue.push(resolve(dirname(file), m[1]));
  }
  return [...seen].map((f) => relative(dir, f));
}

note('bundle sizes');
const chunks = chunkSizes(distDir);
const staticInitial = staticInitialJs(distDir);
results.bundle = { dist: relative(root, distDir) || '.', chunks, staticInitial };

// three.js alone: the names the start-up code uses from three and its addons, tree-shaken
// and minified by the same Vite, as a one-file entry; and three's full module build.
function startupThreeImports() {
  const names = new Map(); // module -> Set of names
  const add = (module, name) => (names.get(module) ?? names.set(module, new Set()).get(module)).add(name);
  const seen = new Set();
  const queue = [resolve(root, 'src/main.ts')];
  while (queue.length) {
    const file = queue.pop();
    if (seen.has(file) || !existsSync(file)) continue;
    seen.add(file);
    const code = readFileSync(file, 'utf8');
    // src/main.ts reaches the viewer through import('./startApp.ts')
    for (const m of code.matchAll(/\bimport\(\s*'(\.[^']+)'\s*\)/g)) queue.push(resolve(dirname(file), m[1]));
    for (const m of code.matchAll(/^import\s+(?!type\b)([^'";]*?)\s*from\s*'([^']+)'/gm)) {
      const [clause, source] = [m[1], m[2]];
      if (source.startsWith('.')) {
        queue.push(resolve(dirname(file), source));
      } else if (source === 'three' || source.startsWith('three/')) {
        const star = clause.match(/\*\s+as\s+(\w+)/);
        if (star) for (const use of code.matchAll(new RegExp(`\\b${star[1]}\\.([A-Za-z_$][\\w$]*)`, 'g'))) add(source, use[1]);
        const named = clause.match(/\{([^}]*)\}/);
        if (named)
          for (const part of named[1].split(',')) {
            const name = part
              .trim()
              .replace(/^type\s+/, '')
              .split(/\s+as\s+/)[0];
            if (name && !part.trim().startsWith('type ')) add(source, name);
          }
      }
    }
  }
  return { modules: [...seen].map((f) => relative(root, f)), names: Object.fromEntries([...names].map(([m, s]) => [m, [...s].sort()])) };
}
note('three.js floor build');
const threeUse = startupThreeImports();
// keep the runtime exports only (THREE.IUniform and the like are types)
for (const [module, list] of Object.entries(threeUse.names)) {
  const exports = await import(module);
  threeUse.names[module] = list.filter((name) => name in exports);
}
const floorDir = resolve(root, 'node_modules/.cache/bench-three-floor');
mkdirSync(floorDir, { recursive: true });
async function buildSize(name, source) {
  const entry = join(floorDir, `${name}.js`);
  writeFileSync(entry, source);
  const out = join(floorDir, `dist-${name}`);
  await build({
    root: floorDir,
    configFile: false,
    logLevel: 'warn',
    build: { outDir: out, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 10_000, rollupOptions: { input: entry } },
  });
  const built = chunkSizes(out, true);
  return { raw: built.reduce((s, c) => s + c.raw, 0), gzip: built.reduce((s, c) => s + c.gzip, 0) };
}
const usedSource = Object.entries(threeUse.names)
  .map(
    ([module, list], i) =>
      `import { ${list.map((n, j) => `${n} as m${i}_${j}`).join(', ')} } from '${module}';\nconsole.log(${list.map((n, j) => `m${i}_${j}`).join(', ')});`,
  )
  .join('\n');
results.threeFloor = {
  names: threeUse.names,
  fromModules: threeUse.modules.length,
  ...(await buildSize('used', usedSource + '\n')),
  wholeModuleBuild: await buildSize('whole', "import * as THREE from 'three';\nconsole.log(THREE);\n"),
};

// ---------- smoothed normals (Node) ----------
note('smoothed normals (Node)');
const benchBuildDir = resolve(root, 'node_modules/.cache/bench-node');
await build({
  root,
  configFile: false,
  logLevel: 'warn',
  build: {
    ssr: true,
    outDir: benchBuildDir,
    emptyOutDir: true,
    target: 'node20',
    rollupOptions: {
      input: {
        normalsBench: resolve(root, 'tests/bench/normalsBench.ts'),
        curvatureBench: resolve(root, 'tests/bench/curvatureBench.ts'),
        scaleSmoothingBench: resolve(root, 'tests/bench/scaleSmoothingBench.ts'),
      },
      output: { entryFileNames: '[name].mjs' },
    },
  },
  ssr: { noExternal: true },
});
const normalsOut = execFileSync(
  process.execPath,
  ['--max-old-space-size=8192', join(benchBuildDir, 'normalsBench.mjs'), ...P.torus.map(String), String(P.normalRepetitions)],
  { encoding: 'utf8', maxBuffer: 1 << 24 },
);
results.normals = JSON.parse(normalsOut.trim().split('\n').pop());
// n_s at the default and the largest sigma on the big-mesh torus (issue 24)
const scaleOut = execFileSync(
  process.execPath,
  ['--max-old-space-size=8192', join(benchBuildDir, 'scaleSmoothingBench.mjs'), String(P.scaleSegments), String(P.scaleRepetitions)],
  { encoding: 'utf8', maxBuffer: 1 << 24 },
);
results.scaleSmoothing = JSON.parse(scaleOut.trim().split('\n').pop());

// ---------- per-vertex curvature precompute (Node) ----------
// On the armadillo; without it on a generated torus of the same size, so the code still runs
// (the target is then not evaluated).
note('per-vertex curvature precompute (Node)');
const hasArmadillo = existsSync(armadilloPath);
const curvatureOut = execFileSync(
  process.execPath,
  [
    '--max-old-space-size=8192',
    join(benchBuildDir, 'curvatureBench.mjs'),
    hasArmadillo ? armadilloPath : '',
    String(P.curvatureRepetitions),
  ],
  { encoding: 'utf8', maxBuffer: 1 << 24 },
);
results.curvature = {
  ...JSON.parse(curvatureOut.trim().split('\n').pop()),
  ...(hasArmadillo
    ? {}
    : { substitute: `no armadillo.obj in ${modelsDir} (set MODELS_DIR to the folder holding it): a generated torus instead` }),
};

// ---------- browser ----------
const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
await installSettledEvaluate(browser);
const pageErrors = [];
async function benchPage(context, width, height) {
  const page = await context.newPage();
  await page.setViewportSize({ width: Math.max(width, 800), height: Math.max(height, 600) });
  page.on('pageerror', (error) => pageErrors.push(error.message));
  page.on('console', (m) => m.type() === 'error' && note(`[console] ${m.text()}`));
  await page.goto(new URL('bench.html', baseUrl).href);
  await page.waitForFunction(() => window.bench !== undefined);
  return page;
}
function frameCases() {
  const cases = [{ label: 'flat-colour floor', floor: true }];
  for (const mode of framesOnly ? ['blinn-phong', 'enhanced-blinn-phong', ...extraModes] : MODES)
    cases.push({ label: mode, patch: { mode, curvatureMethod: ESTIMATORS[0] } });
  for (const method of framesOnly ? ['shape-operator'] : ESTIMATORS.slice(1))
    cases.push({ label: `enhanced-blinn-phong/${method}`, patch: { mode: 'enhanced-blinn-phong', curvatureMethod: method } });
  return cases;
}
function summarise(run) {
  const byLabel = Object.fromEntries(run.results.map((r) => [r.label, r]));
  const floor = byLabel['flat-colour floor'].perRepetitionMs;
  const plain = byLabel['blinn-phong'].perRepetitionMs;
  const floorWall = byLabel['flat-colour floor'].wallClockMs;
  const plainWall = byLabel['blinn-phong'].wallClockMs;
  // ratios paired within each repetition (same moment, so drift cancels), then the median
  return run.results.map((r) => ({
    ...r,
    medianMs: median(r.perRepetitionMs),
    toFloor: median(r.perRepetitionMs.map((t, i) => t / floor[i])),
    toBlinnPhong: median(r.perRepetitionMs.map((t, i) => t / plain[i])),
    wallClockMedianMs: median(r.wallClockMs),
    wallClockToFloor: median(r.wallClockMs.map((t, i) => t / floorWall[i])),
    wallClockToBlinnPhong: median(r.wallClockMs.map((t, i) => t / plainWall[i])),
  }));
}
try {
  const context = await browser.newContext();
  await context.route('**/bench-models/armadillo.obj', (route) =>
    route.fulfill({ body: readFileSync(armadilloPath), contentType: 'text/plain' }),
  );

  // fill-bound
  note(`frames, fill-bound: ${FILL_SCENE.model} ${FILL_SCENE.tessellation} at ${P.fill.width}x${P.fill.height}`);
  let page = await benchPage(context, P.fill.width, P.fill.height);
  const setup = await page.evaluate(([w, h, s]) => window.bench.setup(w, h, s), [P.fill.width, P.fill.height, FILL_SCENE]);
  results.renderer = setup.renderer;
  const fillInfo = await page.evaluate(() => window.bench.modelInfo());
  const fillRun = await page.evaluate(([c, r, f]) => window.bench.timeCases(c, r, f), [frameCases(), P.repetitions, P.frames]);
  results.fill = {
    ...P.fill,
    drawingBuffer: setup.drawingBuffer,
    scene: FILL_SCENE,
    model: fillInfo,
    timing: fillRun.method,
    cases: summarise(fillRun),
  };
  if (framesOnly) {
    await browser.close();
    preview?.kill();
    printFrames(
      `fill-bound, --frames-only: ${FILL_SCENE.model} ${FILL_SCENE.tessellation}, ${setup.drawingBuffer.join('x')}`,
      results.fill,
    );
    // on a loaded machine other work only ever adds time: the fastest repetition is the least disturbed
    const fastest = (label) => Math.min(...fillCase(label).perRepetitionMs);
    for (const c of results.fill.cases)
      log(
        `${c.label}: per repetition ${c.perRepetitionMs.map((t) => t.toFixed(1)).join(' ')} ms; fastest x b-phong ${(fastest(c.label) / fastest('blinn-phong')).toFixed(2)}`,
      );
    const target = costTarget();
    log(`\n${target.pass ? 'PASS' : 'FAIL'}  ${target.name}: ${target.measured}`);
    if (pageErrors.length) log(`page errors: ${pageErrors.join('; ')}`);
    process.exit(pageErrors.length ? 1 : 0);
  }

  // shader variants: every program the runs above compiled, source length and compile time
  note('shader variants: source length and compile time');
  const sources = await page.evaluate(() => window.bench.variantSources().map(({ vertexSource, fragmentSource, ...rest }) => rest));
  const compile = await page.evaluate((r) => window.bench.compileTimes(r), P.compileRepetitions);
  results.variants = sources.map((s, i) => ({ ...s, compileMedianMs: compile[i].medianMs, compileSamplesMs: compile[i].samplesMs }));
  await page.close();

  // vertex-bound
  if (existsSync(armadilloPath)) {
    note(`frames, vertex-bound: armadillo at ${P.vertex.width}x${P.vertex.height}`);
    page = await benchPage(context, P.vertex.width, P.vertex.height);
    await page.evaluate(([w, h]) => window.bench.setup(w, h, { model: 'sphere', tessellation: 200 }), [P.vertex.width, P.vertex.height]);
    await page.evaluate((url) => window.bench.loadObj(url, 'armadillo.obj'), new URL('bench-models/armadillo.obj', baseUrl).href);
    const info = await page.evaluate(() => window.bench.modelInfo());
    const run = await page.evaluate(([c, r, f]) => window.bench.timeCases(c, r, f), [frameCases(), P.repetitions, P.frames]);
    results.vertex = { ...P.vertex, model: { file: armadilloPath, ...info }, timing: run.method, cases: summarise(run) };
    await page.close();
  } else {
    results.vertex = { skipped: `no armadillo.obj in ${modelsDir} (set MODELS_DIR to the folder holding it)` };
  }
  await context.close();

  // start-up against the bare three.js floor, cold and warm, interleaved (scripts/benchStartup.mjs)
  note('start-up against the floor');
  results.startup = await measureStartup(browser, baseUrl, { runs: P.startupRuns, onPageError: (message) => pageErrors.push(message) });
  // buffer uploads of a probe in a plain mode (scripts/benchUploads.mjs)
  note('buffer uploads');
  results.uploads = await measureUploads(browser, baseUrl, {
    ...(quick ? { tessellation: 100_000 } : { plySegments: 1000 }),
    onPageError: (message) => pageErrors.push(message),
  });
  // a 2M-triangle binary PLY against three's PLYLoader + mergeVertices + computeVertexNormals (scripts/benchBigMesh.mjs)
  note('big mesh against three.js');
  results.bigMesh = await measureBigMesh(browser, baseUrl, {
    runs: quick ? 1 : 3,
    segments: quick ? 500 : 1000,
    onPageError: (message) => pageErrors.push(message),
  });
  const timeToReady = (page) =>
    page
      .waitForFunction(() => window.shading !== undefined, null, { polling: 5, timeout: 120_000 })
      .then(() =>
        page.evaluate(async () => {
          await window.shading.ready();
          return performance.now();
        }),
      );

  // idle cost, on the real app (index.html): rAF callbacks and WebGL draw calls counted by
  // an init script, main-thread task time from CDP Performance.getMetrics; then while
  // orbiting with a mouse drag, then idle again. And renderer.info.render.frame on bench.html.
  note('idle cost');
  const idleContext = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await idleContext.addInitScript(() => {
    const counts = { raf: 0, draws: 0 };
    window.__benchCounts = counts;
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) =>
      raf((t) => {
        counts.raf++;
        cb(t);
      });
    for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
      const original = WebGL2RenderingContext.prototype[name];
      WebGL2RenderingContext.prototype[name] = function (...args) {
        counts.draws++;
        return original.apply(this, args);
      };
    }
  });
  const idlePage = await idleContext.newPage();
  await idlePage.goto(baseUrl);
  await timeToReady(idlePage);
  await idlePage.waitForTimeout(500);
  // once the view rests the app draws one supersampled still frame; idle is what follows it
  const stillFrameShown = (page) => page.waitForFunction(() => window.shading.frames().showingStill);
  await stillFrameShown(idlePage);
  const cdp = await idleContext.newCDPSession(idlePage);
  await cdp.send('Performance.enable');
  const metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  const counts = () => idlePage.evaluate(() => ({ ...window.__benchCounts }));
  async function window_(label, action) {
    const [m0, c0] = [await metrics(), await counts()];
    const t0 = performance.now();
    await action();
    const seconds = (performance.now() - t0) / 1000;
    const [m1, c1] = [await metrics(), await counts()];
    return {
      label,
      seconds,
      rafCallbacks: c1.raf - c0.raf,
      drawCalls: c1.draws - c0.draws,
      taskMs: (m1.TaskDuration - m0.TaskDuration) * 1000,
      scriptMs: (m1.ScriptDuration - m0.ScriptDuration) * 1000,
      cpuPercent: ((m1.TaskDuration - m0.TaskDuration) / seconds) * 100,
    };
  }
  const drag = async (page) => {
    const box = await page.locator('canvas').first().boundingBox();
    const [x, y] = [box.x + box.width * 0.4, box.y + box.height * 0.5];
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 40; i++) {
      await page.mouse.move(x + i * 6, y + Math.sin(i / 6) * 30);
      await page.waitForTimeout(25);
    }
    await page.mouse.up();
  };
  const idle = [];
  idle.push(await window_('idle', () => idlePage.waitForTimeout(P.idleSeconds * 1000)));
  idle.push(await window_('orbiting (mouse drag, 40 moves)', () => drag(idlePage)));
  await stillFrameShown(idlePage);
  idle.push(await window_('idle after orbiting', () => idlePage.waitForTimeout(P.idleSeconds * 1000)));
  await idleContext.close();

  const rendererContext = await browser.newContext();
  const probe = await benchPage(rendererContext, 1280, 720);
  await probe.evaluate(() => window.bench.setup(1280, 720, {}));
  await probe.waitForTimeout(500);
  const benchStillFrame = () => probe.waitForFunction(() => window.bench.counters().showingStill);
  await benchStillFrame();
  const frameCount = async (label, action) => {
    const c0 = await probe.evaluate(() => window.bench.counters());
    await action();
    const c1 = await probe.evaluate(() => window.bench.counters());
    return {
      label,
      rendererFrames: c1.rendererFrames - c0.rendererFrames,
      renderedEvents: c1.renderedEvents - c0.renderedEvents,
      rafCallbacks: c1.rafCallbacks - c0.rafCallbacks,
    };
  };
  const rendererFrames = [
    await frameCount('idle', () => probe.waitForTimeout(P.idleSeconds * 1000)),
    await frameCount('orbiting (mouse drag, 40 moves)', () => drag(probe)),
  ];
  await benchStillFrame();
  rendererFrames.push(await frameCount('idle after orbiting', () => probe.waitForTimeout(P.idleSeconds * 1000)));
  await rendererContext.close();
  results.idle = { app: idle, rendererInfo: rendererFrames };
} finally {
  await browser.close();
  preview?.kill();
}
results.pageErrors = pageErrors;

// ---------- initial JS ----------
const fetchedJs = results.startup.fetchedJs;
const initialGzip = fetchedJs.reduce((s, f) => s + f.gzip, 0);
const initialRaw = fetchedJs.reduce((s, f) => s + f.raw, 0);
const workerJs = fetchedJs.filter((f) => /worker/i.test(f.url));
results.initialJs = {
  files: fetchedJs,
  raw: initialRaw,
  gzip: initialGzip,
  mainThreadGzip: initialGzip - workerJs.reduce((s, f) => s + f.gzip, 0),
  budgetGzip: INITIAL_JS_BUDGET_GZIP,
};

// ---------- targets ----------
/** Issue 24, point 2: n_s on the 2M-triangle torus at the default and the largest sigma; a sigma change on the armadillo (100k triangles). */
function scaleSmoothingTargets(scale, curvature) {
  // the 1000-segment torus has 1,999,500 triangles: --quick's is far smaller
  const full = scale.triangles >= 1_990_000;
  const size = `${scale.triangles.toLocaleString('en')} tris${full ? '' : ' (--quick: not the 2M size)'}`;
  const row = (name, label, limit) => ({
    name: `n_s at the ${label} sigma (${scale.widths[name]} % of the radius, ${scale.sigmaPerEdgeLength[name].toFixed(1)} edge lengths) on 2M triangles <= ${limit / 1000} s`,
    measured: `${scale.medianMs[name].toFixed(0)} ms (${scale.paths[name]}; ${scale.degrees[name]} products on the mesh's series; operator included) on ${size}`,
    pass: full ? scale.medianMs[name] <= limit : null,
  });
  // at the default widths, its floor kept (as dragging sigma keeps it); sigma 2 without a floor beside it
  const change = curvature.medianMs.sigmaDefault;
  const widths = curvature.defaultWidths;
  return [
    row('defaultSigma', 'default', 1500),
    row('largestSigma', 'largest', 4000),
    {
      name: `a sigma change on a 100k-triangle model to the default ${widths.sigma} % (floor ${widths.detailSigma} % kept; n_s and the pair of K(n') in the Worker) <= 100 ms`,
      measured: `${change.toFixed(0)} ms (${curvature.medianMs.sigma2.toFixed(0)} ms to 2 % without a floor) on ${curvature.substitute ? 'the generated torus: no armadillo.obj' : 'the armadillo'}`,
      pass: curvature.substitute ? null : change <= 100,
    },
  ];
}

function fillCase(label) {
  return results.fill.cases.find((c) => c.label === label);
}
// issue 11, point 6: the default enhanced mode (vertex estimator) within 1.2x of plain
function costTarget() {
  const enhanced = fillCase('enhanced-blinn-phong');
  return {
    name: 'enhanced Blinn-Phong <= 1.2x plain Blinn-Phong, fill-bound',
    measured: `${enhanced.toBlinnPhong.toFixed(2)}x at ${P.fill.width}x${P.fill.height} (${results.fill.timing}; wall clock ${enhanced.wallClockToBlinnPhong.toFixed(2)}x)`,
    pass: enhanced.toBlinnPhong <= 1.2,
  };
}
const n = results.normals;
const c = results.curvature;
const fullSize = n.triangles >= 1_000_000;
const sigma0Ratio = n.medianMs.sigma0 / n.medianMs.three;
const idleFrames =
  results.idle.app[0].rafCallbacks +
  results.idle.rendererInfo[0].rendererFrames +
  results.idle.app[2].rafCallbacks +
  results.idle.rendererInfo[2].rendererFrames;
results.targets = [
  costTarget(),
  {
    name: 'smoothed normals sigma 0 at least as fast as three computeVertexNormals',
    measured: `${sigma0Ratio.toFixed(2)}x its time (${n.medianMs.sigma0.toFixed(0)} vs ${n.medianMs.three.toFixed(0)} ms, ${n.triangles.toLocaleString('en')} tris)`,
    pass: sigma0Ratio <= 1,
  },
  {
    name: 'smoothed normals sigma 2 on 1M triangles <= 1 s',
    measured: `${n.medianMs.sigma2.toFixed(0)} ms on ${n.triangles.toLocaleString('en')} tris${fullSize ? '' : ' (--quick: not the 1M size)'}`,
    pass: fullSize ? n.medianMs.sigma2 <= 1000 : null,
  },
  {
    name: `initial JS of the default scene <= ${kb(INITIAL_JS_BUDGET_GZIP)} gzip`,
    measured: `${kb(initialGzip)} gzip (main thread ${kb(results.initialJs.mainThreadGzip)} + worker ${kb(initialGzip - results.initialJs.mainThreadGzip)}); three.js alone ${kb(results.threeFloor.gzip)}`,
    pass: initialGzip <= results.initialJs.budgetGzip,
  },
  {
    name: "per-vertex curvature at load (K(n), K(n_s)) >= 20x faster than three's webgl_materials_curvature algorithm, armadillo",
    measured: `${c.peerToMeanCurvatures.toFixed(1)}x (${c.medianMs.peer.toFixed(0)} vs ${c.medianMs.meanCurvatures.toFixed(1)} ms${c.substitute ? ', on the generated torus: no armadillo.obj' : ''})`,
    pass: c.substitute ? null : c.peerToMeanCurvatures >= 20,
  },
  {
    name: 'no frames while idle (render on demand)',
    measured: `${idleFrames} frames/rAF callbacks in ${2 * P.idleSeconds} s idle x 2 pages; CPU ${results.idle.app[0].cpuPercent.toFixed(1)} % idle`,
    pass: idleFrames === 0,
  },
];
results.targets.push(...scaleSmoothingTargets(results.scaleSmoothing, c));
results.targets.push(...startupTargets(results.startup), ...uploadTargets(results.uploads), ...bigMeshTargets(results.bigMesh));
results.seconds = (performance.now() - startedAt) / 1000;

// ---------- print ----------
log(`# npm run bench${quick ? ' --quick' : ''}`);
log(`renderer: ${results.renderer}`);
log(`machine: ${results.machine.cpus} x ${results.machine.cpu}, Node ${results.machine.node}; ${results.date}`);
function printFrames(title, block) {
  log(`\n## Frame time per mode, ${title}`);
  log(
    `${block.timing}: median of ${P.repetitions} interleaved repetitions x median of ${P.frames} frames; ratios paired per repetition, then their median`,
  );
  log(`wall clock (cross-check): ${P.frames} back-to-back draws + one 1-pixel readPixels, / ${P.frames}, same repetitions`);
  log('                                          ---- GPU timer query ----    ------- wall clock -------');
  log('case                                  median ms  x floor  x b-phong   median ms  x floor  x b-phong  attributes');
  for (const c of block.cases)
    log(
      `${c.label.padEnd(37)} ${fmt(c.medianMs, 1, 9)}  ${fmt(c.toFloor, 2, 7)}  ${fmt(c.toBlinnPhong, 2, 8)}   ${fmt(c.wallClockMedianMs, 1, 9)}  ${fmt(c.wallClockToFloor, 2, 7)}  ${fmt(c.wallClockToBlinnPhong, 2, 8)}  ${c.attributes.join(',')}`,
    );
}
printFrames(
  `fill-bound: ${FILL_SCENE.model}, tessellation ${FILL_SCENE.tessellation} (${results.fill.model.triangleCount} triangles), ${results.fill.drawingBuffer.join('x')}, ${(results.fill.model.coverage * 100).toFixed(0)} % of pixels on the model`,
  results.fill,
);
if (results.vertex.skipped) log(`\n## Frame time per mode, vertex-bound: SKIPPED, ${results.vertex.skipped}`);
else
  printFrames(
    `vertex-bound: armadillo.obj (${results.vertex.model.triangleCount} triangles), ${P.vertex.width}x${P.vertex.height}, ${(results.vertex.model.coverage * 100).toFixed(0)} % of pixels on the model`,
    results.vertex,
  );

log("\n## Shader variants (source as compiled, after three's prefix and the #defines)");
log(
  `compile: vertex + fragment + link in a fresh WebGL2 context, a unique comment per compile (no program cache), median of ${P.compileRepetitions}`,
);
log('vert chars  frag chars  compile ms  variant');
for (const v of [...results.variants].sort((a, b) => a.name.localeCompare(b.name)))
  log(`${String(v.vertexChars).padStart(10)}  ${String(v.fragmentChars).padStart(10)}  ${fmt(v.compileMedianMs, 1, 10)}  ${v.name}`);

printStartup(results.startup, log);
printUploads(results.uploads, log);
printBigMesh(results.bigMesh, log);

log(`\n## Bundle (${results.bundle.dist}), gzip -9`);
log('chunk                                              raw kB   gzip kB');
for (const c of chunks) log(`${c.file.padEnd(48)} ${fmt(c.raw / KB, 1, 8)}  ${fmt(c.gzip / KB, 1, 8)}`);
log(
  `\ninitial JS of the default scene (fetched before ready(), cold run): ${kb(initialRaw)} raw, ${kb(initialGzip)} gzip; budget ${kb(results.initialJs.budgetGzip)} gzip`,
);
for (const f of fetchedJs) log(`  ${f.url.padEnd(46)} ${fmt(f.raw / KB, 1, 8)}  ${fmt(f.gzip / KB, 1, 8)}`);
const staticSet = new Set(staticInitial.map((f) => `/${f}`));
const fetchedMain = fetchedJs.filter((f) => !/worker/i.test(f.url)).map((f) => f.url.replace(/^.*?\/assets\//, '/assets/'));
const onlyFetched = fetchedMain.filter((u) => !staticSet.has(u));
const onlyStatic = [...staticSet].filter((u) => !fetchedMain.includes(u));
log(
  `  static analysis of index.html (module scripts, modulepreloads, their static imports): ${staticInitial.length} file(s), ${kb(chunks.filter((c) => staticSet.has(`/${c.file}`)).reduce((s, c) => s + c.gzip, 0))} gzip`,
);
log(
  `  fetched before ready() but not static (dynamic imports, workers): ${[...onlyFetched, ...workerJs.map((f) => f.url)].join(', ') || 'none'}; static but not fetched: ${onlyStatic.join(', ') || 'none'}`,
);
log(
  `three.js alone (the ${Object.values(results.threeFloor.names).flat().length} names the start-up code imports from three and its addons, built by Vite): ${kb(results.threeFloor.raw)} raw, ${kb(results.threeFloor.gzip)} gzip`,
);
log(
  `three.js whole (import * as THREE, built by Vite): ${kb(results.threeFloor.wholeModuleBuild.raw)} raw, ${kb(results.threeFloor.wholeModuleBuild.gzip)} gzip`,
);

log(
  `\n## Smoothed normals (Node ${n.node}): torus, ${n.triangles.toLocaleString('en')} triangles, ${n.vertices.toLocaleString('en')} vertices, welded; median of ${n.repetitions}, alternating`,
);
log('case                                                     median ms   M triangles/s   x three');
const normalRow = (label, ms) =>
  log(`${label.padEnd(56)} ${fmt(ms, 0, 9)}   ${fmt(n.triangles / ms / 1000, 2, 13)}   ${fmt(ms / n.medianMs.three, 2, 7)}`);
normalRow('three computeVertexNormals', n.medianMs.three);
normalRow('computeSmoothedNormals sigma 0 (one-ring)', n.medianMs.sigma0);
normalRow('computeSmoothedNormals sigma 2 (adjacency + 8 steps)', n.medianMs.sigma2);
normalRow('recomputeSmoothedNormals sigma 2 (adjacency cached)', n.medianMs.sigma2Cached);

log(
  `\n## Per-vertex curvature precompute (Node ${c.node}): ${c.substitute ? `${c.model} (${c.substitute})` : c.model.split('/').pop()}, ${c.triangles.toLocaleString('en')} triangles, ${c.vertices.toLocaleString('en')} vertices; median of ${c.repetitions}, interleaved`,
);
log('case                                                                  median ms   x ours at load');
const curvatureRow = (label, ms) => log(`${label.padEnd(69)} ${fmt(ms, 1, 9)}   ${fmt(ms / c.medianMs.meanCurvatures, 2, 14)}`);
curvatureRow("peer: three's webgl_materials_curvature algorithm (soup, dictionary)", c.medianMs.peer);
curvatureRow(`ours at load: computeMeanCurvatures(mesh, [n, n_s]), n_s at sigma ${c.loadSigma}`, c.medianMs.meanCurvatures);
curvatureRow('  the same through a MeanCurvatureOperator (built, applied twice)', c.medianMs.operatorAtLoad);
curvatureRow('computeVertexCurvature(mesh, n): H and K, one field', c.medianMs.vertexCurvature);
curvatureRow('  the implementation it replaced (b7dbb8d), one field', c.medianMs.vertexCurvatureBefore);
curvatureRow('weldVertices of the soup (for scale: the app welds every model)', c.medianMs.weldSoup);
log(
  `peer / ours at load: ${c.peerToMeanCurvatures.toFixed(1)}x (paired per repetition, median; target >= 20x); computeVertexCurvature before / now: ${c.beforeToVertexCurvature.toFixed(1)}x`,
);
log(
  'per sigma change (Worker): sigma % recomputeSmoothedNormals ms  + K(n_s), kept operator ms  = total ms   K(n_s) by computeMeanCurvatures ms',
);
for (const sigma of c.sigmas)
  log(
    `${String(sigma).padStart(32)}  ${fmt(c.medianMs[`smoothing${sigma}`], 1, 27)}  ${fmt(c.medianMs[`keptOperator${sigma}`], 1, 27)}  ${fmt(c.medianMs[`sigma${sigma}`], 1, 10)}   ${fmt(c.medianMs[`curvature${sigma}`], 1, 34)}`,
  );

log('\n## Idle cost (render on demand)');
log('index.html: window                     seconds  rAF callbacks  draw calls  renderer main-thread task ms  CPU %');
for (const w of results.idle.app)
  log(
    `${w.label.padEnd(38)} ${fmt(w.seconds, 2, 7)}  ${String(w.rafCallbacks).padStart(13)}  ${String(w.drawCalls).padStart(10)}  ${fmt(w.taskMs, 1, 28)}  ${fmt(w.cpuPercent, 1, 5)}`,
  );
log('bench.html (ShadingApp): window        renderer.info.render.frame  rendered events  rAF callbacks');
for (const w of results.idle.rendererInfo)
  log(
    `${w.label.padEnd(38)} ${String(w.rendererFrames).padStart(26)}  ${String(w.renderedEvents).padStart(15)}  ${String(w.rafCallbacks).padStart(13)}`,
  );

log('\n## Targets');
log('| target | measured | result |');
log('|---|---|---|');
for (const t of results.targets) log(`| ${t.name} | ${t.measured} | ${t.pass === null ? 'not evaluated' : t.pass ? 'pass' : 'FAIL'} |`);
if (pageErrors.length) log(`\npage errors: ${pageErrors.join(' | ')}`);
log(`\n${results.seconds.toFixed(0)} s in all`);

mkdirSync(outDir, { recursive: true });
writeFileSync(join(outDir, 'results.json'), JSON.stringify(results, null, 1));
log(`wrote ${join(outDir, 'results.json')}`);
// the README's numbers are this run's (--quick measures smaller sizes than the targets name)
if (!quick && !argv.includes('--no-readme')) {
  const readme = join(root, 'README.md');
  const targetsDoc = join(root, 'docs/benchmarks.md');
  writeFileSync(readme, withBenchHeadline(readFileSync(readme, 'utf8'), results));
  writeFileSync(targetsDoc, withBenchTargets(readFileSync(targetsDoc, 'utf8'), results));
  log(`rewrote the measured speed and size in ${readme} and ${targetsDoc}`);
}
