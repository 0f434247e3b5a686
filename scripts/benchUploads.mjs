// Buffer uploads (issue 14, no re-uploads): bytes passed to gl.bufferData/bufferSubData
// (scripts/uploadCounter.mjs) when the app loads a mesh in a plain mode, and when a pixel
// probe there adds and then removes the derived attributes it reads (n_s, K(n), and the pair
// K(n_d), K(n_s) that K(n') is formed from with the detail floor, issue 24); and
// the GPU buffers left alive after the probe. The mesh is the built-in sphere at
// `tessellation` triangles, or with `plySegments` the big-mesh bench's torus PLY of
// 2 x segments² triangles, chosen in the file input (the built-in models stop at 1M).
// Used by scripts/bench.mjs.
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { countUploads, ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER } from './uploadCounter.mjs';
import { writeTorusPly } from './benchBigMesh.mjs';

const MB = 1e6;

export async function measureUploads(browser, baseUrl, { tessellation = 1_000_000, plySegments = null, onPageError = () => {} } = {}) {
  const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
  try {
    await context.addInitScript(countUploads);
    const page = await context.newPage();
    page.on('pageerror', (error) => onPageError(`uploads: ${error.message}`));
    const read = () => page.evaluate(() => structuredClone(window.__uploads));
    const sum = (calls, target) => calls.filter((c) => c.target === target).reduce((s, c) => s + c.bytes, 0);
    let name = 'sphere';
    let sinceLoad = { calls: [] };
    if (plySegments) {
      const file = writeTorusPly(plySegments, join(tmpdir(), `geometry-shading-bench-torus-${plySegments}.ply`));
      name = `torus PLY (${(file.bytes / MB).toFixed(1)} MB, file input)`;
      await page.goto(new URL(`./?model=sphere&tessellation=2000&mode=blinn-phong`, baseUrl).href);
      await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 300_000 });
      await page.evaluate(() => window.shading.ready());
      // the model input comes with the rest of the UI, after the first frame
      await page.waitForFunction(() => document.querySelector('input.model-file-input') && document.querySelector('.model-status'));
      const loads = await page.evaluate(() => Number(document.querySelector('.model-status').dataset.loads));
      sinceLoad = await read();
      await page.setInputFiles('input.model-file-input', file.path);
      await page.waitForFunction((before) => Number(document.querySelector('.model-status').dataset.loads) > before, loads, {
        timeout: 300_000,
      });
      await page.evaluate(() => window.shading.ready());
    } else {
      await page.goto(new URL(`./?model=sphere&tessellation=${tessellation}&mode=blinn-phong`, baseUrl).href);
      await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 300_000 });
      await page.evaluate(() => window.shading.ready());
    }
    const info = await page.evaluate(() => window.shading.modelInfo());
    const all = await read();
    const loaded = { ...all, calls: all.calls.slice(sinceLoad.calls.length) };
    // The centre, else a point on the torus's ring (its centre is the hole): the first the model covers.
    let before = all;
    let reading = null;
    let after = all;
    for (const [x, y] of [
      [400, 300],
      [400, 160],
    ]) {
      before = after;
      reading = await page.evaluate(([px, py]) => window.shading.probe(px, py), [x, y]);
      after = await read();
      if (reading?.covered) break;
    }
    const probeCalls = after.calls.slice(before.calls.length);
    const neededBytes = (3 + 1 + 2) * 4 * info.vertexCount; // n_s, K(n), the pair K(n_d), K(n_s)
    return {
      model: { name, tessellation: plySegments ? null : tessellation, vertexCount: info.vertexCount, triangleCount: info.triangleCount },
      load: {
        indexBytes: sum(loaded.calls, ELEMENT_ARRAY_BUFFER),
        vertexBytes: sum(loaded.calls, ARRAY_BUFFER),
        meshBytes: info.triangleCount * 12 + info.vertexCount * 24,
      },
      probe: {
        covered: reading?.covered ?? false,
        indexBytes: sum(probeCalls, ELEMENT_ARRAY_BUFFER),
        vertexBytes: sum(probeCalls, ARRAY_BUFFER),
        neededBytes,
        buffersLeftAlive: after.created - after.deleted - (before.created - before.deleted),
      },
    };
  } finally {
    await context.close();
  }
}

export function printUploads(result, log = console.log) {
  const { model, load, probe } = result;
  log(
    `\n## Buffer uploads (bytes passed to gl.bufferData/bufferSubData): ${model.name}, ${model.triangleCount.toLocaleString('en')} triangles, ${model.vertexCount.toLocaleString('en')} vertices, blinn-phong`,
  );
  log(
    `load:  index ${(load.indexBytes / MB).toFixed(2)} MB, vertex buffers ${(load.vertexBytes / MB).toFixed(2)} MB (index + position + normal are ${(load.meshBytes / MB).toFixed(2)} MB)`,
  );
  log(
    `probe: index ${(probe.indexBytes / MB).toFixed(2)} MB, vertex buffers ${(probe.vertexBytes / MB).toFixed(2)} MB (n_s + K(n) + the pair K(n_d), K(n_s) are ${(probe.neededBytes / MB).toFixed(2)} MB); buffers left alive after it: ${probe.buffersLeftAlive}`,
  );
}

export function uploadTargets(result) {
  const { probe, model } = result;
  const pass = probe.covered && probe.indexBytes === 0 && probe.vertexBytes <= probe.neededBytes && probe.buffersLeftAlive === 0;
  return [
    {
      name: 'a probe in a plain mode uploads at most the attributes it needs, and frees them',
      measured: `${(probe.vertexBytes / MB).toFixed(2)} MB of ${(probe.neededBytes / MB).toFixed(2)} MB needed, index ${(probe.indexBytes / MB).toFixed(2)} MB, ${probe.buffersLeftAlive} buffers left, on ${model.triangleCount.toLocaleString('en')} triangles${model.triangleCount >= 2_000_000 ? '' : " (not the issue's 2M: --quick)"}`,
      pass,
    },
  ];
}
