// Big meshes against three.js's own path (issue 14, point 4). A 1000 x 1000 torus (1,000,000
// vertices, 2,000,000 triangles) is written as a binary little-endian PLY into the system's
// temporary folder (never into the repository) and chosen in a file input, by path, as a
// user would, in two pages built by the same Vite and served the same way:
//   three: bigmesh-floor.html: PLYLoader parse, BufferGeometryUtils.mergeVertices,
//          computeVertexNormals, one draw with MeshPhongMaterial (src/bench/bigMeshFloorPage.ts);
//   app:   index.html's model file input: the loader Worker, the geometry Worker (weld,
//          normals, smoothed normals), the draw; done when the loader counts the load
//          (data-loads), which it does once ShadingApp.loadTriangles has awaited ready(),
//          i.e. the enhanced frame of the new model is drawn.
// Both times run from the input's change event. Each run is a fresh browser context (its own
// renderer process); the pages alternate which goes first.
// Peak memory: performance.measureUserAgentSpecificMemory needs a cross-origin isolated page,
// which vite preview does not serve, so the page's renderer process is read from Linux /proc:
// its peak resident set (VmHWM, reset through /proc/PID/clear_refs just before the file is
// chosen, or the largest RSS sampled every 5 ms, which is larger when VmHWM missed a peak)
// above its resident set at that moment. That process holds the page's main thread
// and its dedicated Workers, so Worker memory is counted; the GPU process (SwiftShader's copy
// of the buffers) is not. Compared with the mesh's own typed arrays: positions and normals
// (Float32 xyz per vertex) and the index (Uint32 per corner).
// Used by scripts/bench.mjs; `node scripts/benchBigMesh.mjs [--runs N] [--segments N] [--base-url URL] [--app-query '&k=v']`
// runs this section alone (building and serving the app itself without --base-url); --app-query
// adds settings to the app's address (e.g. '&curvatureMethod=shape-operator').
import { readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { setInterval, clearInterval } from 'node:timers';

const MB = 1024 * 1024;
const VIEWPORT = { width: 1280, height: 800 };
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted.length ? sorted[Math.floor(sorted.length / 2)] : NaN;
};

/** A torus (R = 1, r = 0.6, the app's built-in radii) of segments x segments quads, as binary PLY. */
export function writeTorusPly(segments, path) {
  const vertexCount = segments * segments;
  const triangleCount = 2 * vertexCount;
  const header = Buffer.from(
    [
      'ply',
      'format binary_little_endian 1.0',
      `element vertex ${vertexCount}`,
      'property float x',
      'property float y',
      'property float z',
      `element face ${triangleCount}`,
      'property list uchar uint vertex_indices',
      'end_header',
      '',
    ].join('\n'),
  );
  const body = Buffer.alloc(vertexCount * 12 + triangleCount * 13);
  let o = 0;
  for (let i = 0; i < segments; i++) {
    const u = (2 * Math.PI * i) / segments;
    for (let j = 0; j < segments; j++) {
      const v = (2 * Math.PI * j) / segments;
      const ring = 1 + 0.6 * Math.cos(v);
      o = body.writeFloatLE(ring * Math.cos(u), o);
      o = body.writeFloatLE(ring * Math.sin(u), o);
      o = body.writeFloatLE(0.6 * Math.sin(v), o);
    }
  }
  const id = (i, j) => (i % segments) * segments + (j % segments);
  for (let i = 0; i < segments; i++) {
    for (let j = 0; j < segments; j++) {
      for (const [a, b, c] of [
        [id(i, j), id(i + 1, j), id(i + 1, j + 1)],
        [id(i, j), id(i + 1, j + 1), id(i, j + 1)],
      ]) {
        o = body.writeUInt8(3, o);
        o = body.writeUInt32LE(a, o);
        o = body.writeUInt32LE(b, o);
        o = body.writeUInt32LE(c, o);
      }
    }
  }
  writeFileSync(path, Buffer.concat([header, body]));
  return { path, bytes: header.length + body.length, vertexCount, triangleCount };
}

function procStatus(pid) {
  try {
    const status = readFileSync(`/proc/${pid}/status`, 'utf8');
    const kB = (key) => Number(new RegExp(`^${key}:\\s+(\\d+)`, 'm').exec(status)?.[1] ?? NaN);
    return {
      rss: kB('VmRSS') * 1024,
      peak: kB('VmHWM') * 1024,
      shared: kB('RssShmem') * 1024,
      file: kB('RssFile') * 1024,
      anon: kB('RssAnon') * 1024,
    };
  } catch {
    return null;
  }
}

/** Renderer processes of the browser now: pid -> resident bytes. */
async function rendererPids(browser) {
  const session = await browser.newBrowserCDPSession();
  const { processInfo } = await session.send('SystemInfo.getProcessInfo');
  await session.detach();
  return processInfo.filter((p) => p.type === 'renderer').map((p) => p.id);
}

let timelinesWritten = 0;

/** One load of the torus in `which` page of a fresh context: stage times and the renderer's peak memory. */
async function oneLoad(browser, baseUrl, which, file, onPageError, appQuery) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  page.on('pageerror', (error) => onPageError(`${which}: ${error.message}`));
  try {
    if (which === 'three') {
      await page.goto(new URL('bigmesh-floor.html', baseUrl).href);
      await page.waitForFunction(() => document.getElementById('ply-file') !== null);
    } else {
      // A small built-in model first, so the load replaces it as a user's would.
      await page.goto(new URL(`./?model=sphere&tessellation=2000${appQuery}`, baseUrl).href);
      await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 120_000 });
      await page.evaluate(() => window.shading.ready());
      // the model input comes with the rest of the UI, after the first frame
      await page.waitForFunction(() => document.querySelector('input.model-file-input') && document.querySelector('.model-status'));
      await page.evaluate(() => {
        const w = window;
        w.bigMeshStages = [];
        document.querySelector('input.model-file-input').addEventListener('change', () => (w.bigMeshChanged = performance.now()), {
          capture: true,
        });
        const label = document.querySelector('.status-progress span');
        new window.MutationObserver(() => {
          const text = label.textContent ?? '';
          const last = w.bigMeshStages[w.bigMeshStages.length - 1];
          // The stage names without the file name and the Worker's percentages.
          const stage = text.replace(/^.*?:\s*/, '').replace(/\s*\d+\s*%.*$/, '');
          if (text && (!last || last.stage !== stage)) w.bigMeshStages.push({ stage, at: performance.now() });
        }).observe(label, { childList: true, characterData: true, subtree: true });
        const status = document.querySelector('.model-status');
        w.bigMeshLoads = Number(status.dataset.loads);
        // The loader counts a load once loadTriangles has resolved, which is after ready(): the
        // enhanced frame of the new model has been drawn.
        new window.MutationObserver(() => (w.bigMeshDrawn ??= performance.now())).observe(status, {
          attributes: true,
          attributeFilter: ['data-loads'],
        });
      });
    }
    // Every renderer process's peak is reset here; the page's own is the one whose peak then
    // rises (only one page is open, and it alone does work).
    const baselines = new Map();
    for (const pid of await rendererPids(browser)) {
      try {
        writeFileSync(`/proc/${pid}/clear_refs`, '5'); // resets VmHWM to the current RSS
        baselines.set(pid, procStatus(pid).rss);
      } catch {
        // not ours to reset, or gone
      }
    }
    // RSS every 5 ms, to name the stage that holds the peak (page stage times are on its own clock).
    const timeOrigin = await page.evaluate(() => performance.timeOrigin);
    const timeline = [];
    const sampler = setInterval(() => {
      const now = Date.now() - timeOrigin;
      for (const pid of baselines.keys()) {
        const status = procStatus(pid);
        if (status)
          timeline.push({
            pid,
            at: now,
            above: status.rss - baselines.get(pid),
            shared: status.shared,
            file: status.file,
            anon: status.anon,
          });
      }
    }, 5);
    await page.setInputFiles(which === 'three' ? '#ply-file' : 'input.model-file-input', file.path);
    let result;
    try {
      if (which === 'three') {
        await page.waitForFunction(() => window.bigMeshFloor !== undefined, null, { timeout: 300_000, polling: 20 });
        const t = await page.evaluate(() => window.bigMeshFloor);
        if (t.error) throw new Error(`three's path failed: ${t.error}`);
        result = {
          totalMs: t.drawn - t.changed,
          stages: [
            ['read the file', t.read - t.changed],
            ['PLYLoader.parse', t.parsed - t.read],
            ['mergeVertices', t.merged - t.parsed],
            ['computeVertexNormals', t.normals - t.merged],
            ['draw (MeshPhongMaterial)', t.drawn - t.normals],
          ],
          stageStarts: [
            ['read the file', t.changed],
            ['PLYLoader.parse', t.read],
            ['mergeVertices', t.parsed],
            ['computeVertexNormals', t.merged],
            ['draw (MeshPhongMaterial)', t.normals],
            ['(drawn)', t.drawn],
          ],
          vertexCount: t.vertexCount,
          triangleCount: t.triangleCount,
        };
      } else {
        await page.waitForFunction(() => Number(document.querySelector('.model-status').dataset.loads) > window.bigMeshLoads, null, {
          timeout: 300_000,
          polling: 20,
        });
        const { changed, drawn, stages } = await page.evaluate(() => ({
          changed: window.bigMeshChanged,
          drawn: window.bigMeshDrawn,
          stages: window.bigMeshStages,
        }));
        const info = await page.evaluate(() => window.shading.modelInfo());
        const messages = await page.locator('.status-message').allTextContents();
        if (messages.length) throw new Error(`the app showed: ${messages.join(' | ')}`);
        result = {
          totalMs: drawn - changed,
          stages: stages.map((s, i) => [s.stage, (stages[i + 1]?.at ?? drawn) - s.at]),
          stageStarts: [['(change event)', changed], ...stages.map((s) => [s.stage, s.at]), ['(drawn)', drawn]],
          untilFirstStageMs: stages.length ? stages[0].at - changed : null,
          vertexCount: info.vertexCount,
          triangleCount: info.triangleCount,
        };
      }
    } finally {
      clearInterval(sampler);
    }
    result.peakStage = peakStageOf(timeline, result.stageStarts ?? []);
    if (process.env.BIGMESH_TIMELINE)
      writeFileSync(
        `${process.env.BIGMESH_TIMELINE}-${which}-${++timelinesWritten}.json`,
        JSON.stringify({ timeline, stageStarts: result.stageStarts }),
      );
    // VmHWM can miss a peak: the kernel records it when memory is unmapped, not when it is
    // given back with madvise (as allocators free large blocks), so the 5 ms samples count too.
    const rises = [...baselines].map(([pid, rss]) => (procStatus(pid)?.peak ?? NaN) - rss).filter((x) => !Number.isNaN(x));
    const sampled = timeline.map((sample) => sample.above);
    result.peakAboveStartBytes = rises.length ? Math.max(...rises, ...sampled) : null;
    return result;
  } finally {
    await context.close();
  }
}

/** The stage during which the page's process was largest, and by how much it had grown then. */
function peakStageOf(timeline, stageStarts) {
  let peak = null;
  for (const sample of timeline) if (!peak || sample.above > peak.above) peak = sample;
  if (!peak) return null;
  let stage = '(before the change event)';
  for (const [name, at] of stageStarts) if (at <= peak.at) stage = name;
  const start = stageStarts[0]?.[1] ?? peak.at;
  return { stage, atMs: peak.at - start, aboveBytes: peak.above };
}

export async function measureBigMesh(browser, baseUrl, { runs = 3, segments = 1000, onPageError = () => {}, appQuery = '' } = {}) {
  const path = join(tmpdir(), `geometry-shading-bench-torus-${segments}.ply`);
  const file = writeTorusPly(segments, path);
  const meshBytes = file.vertexCount * 12 * 2 + file.triangleCount * 3 * 4;
  const samples = { three: [], app: [] };
  for (let run = 0; run < runs; run++) {
    for (const which of run % 2 === 0 ? ['three', 'app'] : ['app', 'three']) {
      samples[which].push(await oneLoad(browser, baseUrl, which, file, onPageError, appQuery));
    }
  }
  const ratios = samples.app.map((a, i) => a.totalMs / samples.three[i].totalMs);
  const memoryRatios = samples.app.map((a) => (a.peakAboveStartBytes === null ? NaN : a.peakAboveStartBytes / meshBytes));
  return {
    runs,
    file: { bytes: file.bytes, vertexCount: file.vertexCount, triangleCount: file.triangleCount },
    meshBytes,
    samples,
    medianMs: { three: median(samples.three.map((s) => s.totalMs)), app: median(samples.app.map((s) => s.totalMs)) },
    ratio: median(ratios),
    ratios,
    memoryRatio: median(memoryRatios),
    memoryRatios,
    threeMemoryRatio: median(samples.three.map((s) => (s.peakAboveStartBytes ?? NaN) / meshBytes)),
    memoryMethod:
      'renderer process peak RSS (the larger of /proc VmHWM, reset at the file choice, and RSS sampled every 5 ms) above its RSS then; includes the Workers, not the GPU process',
  };
}

export function printBigMesh(result, log = console.log) {
  const f = (x, d = 0) => (x === null || x === undefined || Number.isNaN(x) ? 'n/a' : x.toFixed(d));
  log(
    `\n## Big mesh: ${result.file.triangleCount.toLocaleString('en')}-triangle binary PLY (torus, ${(result.file.bytes / MB).toFixed(1)} MB), from the file input's change event to the drawn model; ${result.runs} interleaved runs each, fresh context per run`,
  );
  log(`peak memory: ${result.memoryMethod}; mesh typed arrays (positions, normals, index): ${(result.meshBytes / MB).toFixed(1)} MB`);
  for (const which of ['three', 'app']) {
    const list = result.samples[which];
    log(
      `${which === 'three' ? "three's path" : 'the app (to the drawn enhanced frame)'}: median ${f(result.medianMs[which])} ms; runs [${list.map((s) => f(s.totalMs)).join(', ')}]; peak above start MB [${list.map((s) => f((s.peakAboveStartBytes ?? NaN) / MB)).join(', ')}]`,
    );
    const stageNames = [...new Set(list.flatMap((s) => s.stages.map(([name]) => name)))];
    for (const name of stageNames) {
      const times = list.map((s) => s.stages.filter(([n]) => n === name).reduce((sum, [, ms]) => sum + ms, 0));
      log(`  ${name.padEnd(40)} median ${f(median(times)).padStart(6)} ms  [${times.map((t) => f(t)).join(', ')}]`);
    }
    log(
      `  ${'(largest RSS sampled, every 5 ms: in stage)'.padEnd(40)} ${list.map((s) => (s.peakStage ? `${s.peakStage.stage} at ${f(s.peakStage.atMs)} ms, ${f(s.peakStage.aboveBytes / MB)} MB` : 'n/a')).join('; ')}`,
    );
    if (which === 'app')
      log(
        `  ${'(change event to the first stage shown)'.padEnd(40)} median ${f(median(list.map((s) => s.untilFirstStageMs))).padStart(6)} ms`,
      );
  }
  log(
    `app / three: ${result.ratio.toFixed(2)}x (paired per run: ${result.ratios.map((r) => r.toFixed(2)).join(', ')}); app peak / mesh arrays: ${f(result.memoryRatio, 2)}x (${result.memoryRatios.map((r) => f(r, 2)).join(', ')}); three's path: ${f(result.threeMemoryRatio, 2)}x`,
  );
}

/** The issue's targets: at most half of three's time; peak memory at most 2.5x the mesh's arrays. */
export function bigMeshTargets(result) {
  return [
    {
      name: `${(result.file.triangleCount / 1e6).toFixed(1)}M-triangle binary PLY: file to drawn model <= 0.5x three's path (PLYLoader, mergeVertices, computeVertexNormals, Phong draw)`,
      measured: `${result.ratio.toFixed(2)}x (${result.medianMs.app.toFixed(0)} vs ${result.medianMs.three.toFixed(0)} ms, median of ${result.runs}; paired ${result.ratios.map((r) => r.toFixed(2)).join(', ')})`,
      pass: result.ratio <= 0.5,
    },
    {
      name: `${(result.file.triangleCount / 1e6).toFixed(1)}M-triangle binary PLY: page peak memory <= 2.5x the mesh typed arrays`,
      measured: Number.isNaN(result.memoryRatio)
        ? 'not measured (no /proc access to the renderer process)'
        : `${result.memoryRatio.toFixed(2)}x of ${(result.meshBytes / MB).toFixed(0)} MB (renderer process incl. Workers, peak RSS above start; three's path ${result.threeMemoryRatio.toFixed(2)}x)`,
      pass: Number.isNaN(result.memoryRatio) ? null : result.memoryRatio <= 2.5,
    },
  ];
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { chromium } = await import('@playwright/test');
  const { dirname, resolve } = await import('node:path');
  const { chromiumPath, swiftShaderArgs } = await import('./chromium.mjs');
  const { installSettledEvaluate } = await import('./settledEvaluate.mjs');
  const { servedBuild, BENCH_SERVE } = await import('./servedBuild.mjs');
  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const argv = process.argv.slice(2);
  const option = (name, fallback) => (argv.includes(`--${name}`) ? argv[argv.indexOf(`--${name}`) + 1] : fallback);
  const { baseUrl, preview } = await servedBuild(root, 'bench-bigmesh', option('base-url', null), BENCH_SERVE);
  const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
  await installSettledEvaluate(browser);
  const errors = [];
  try {
    const result = await measureBigMesh(browser, baseUrl, {
      runs: Number(option('runs', 3)),
      segments: Number(option('segments', 1000)),
      onPageError: (m) => errors.push(m),
      appQuery: option('app-query', ''),
    });
    printBigMesh(result);
    for (const t of bigMeshTargets(result))
      console.log(`| ${t.name} | ${t.measured} | ${t.pass === null ? 'not evaluated' : t.pass ? 'pass' : 'FAIL'} |`);
    if (errors.length) console.log(`page errors: ${errors.join(' | ')}`);
  } finally {
    await browser.close();
    preview?.kill();
  }
}
