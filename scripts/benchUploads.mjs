// Buffer uploads (issue 14, no re-uploads): bytes passed to gl.bufferData/bufferSubData
// (scripts/uploadCounter.mjs) when the app loads a generated mesh in a plain mode, and when
// a pixel probe there adds and then removes the derived attributes it reads (n_s, K(n),
// K(n_s)); and the GPU buffers left alive after the probe. Used by scripts/bench.mjs.
import { countUploads, ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER } from './uploadCounter.mjs';

const MB = 1e6;

export async function measureUploads(browser, baseUrl, { tessellation = 1_000_000, onPageError = () => {} } = {}) {
  const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
  try {
    await context.addInitScript(countUploads);
    const page = await context.newPage();
    page.on('pageerror', (error) => onPageError(`uploads: ${error.message}`));
    await page.goto(new URL(`./?model=sphere&tessellation=${tessellation}&mode=blinn-phong`, baseUrl).href);
    await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 300_000 });
    await page.evaluate(() => window.shading.ready());
    const info = await page.evaluate(() => window.shading.modelInfo());
    const read = () => page.evaluate(() => structuredClone(window.__uploads));
    const sum = (calls, target) => calls.filter((c) => c.target === target).reduce((s, c) => s + c.bytes, 0);
    const loaded = await read();
    const before = loaded;
    const reading = await page.evaluate(() => window.shading.probe(400, 300));
    const after = await read();
    const probeCalls = after.calls.slice(before.calls.length);
    const neededBytes = (3 + 1 + 1) * 4 * info.vertexCount; // n_s, K(n), K(n_s)
    return {
      model: { name: 'sphere', tessellation, vertexCount: info.vertexCount, triangleCount: info.triangleCount },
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
    `probe: index ${(probe.indexBytes / MB).toFixed(2)} MB, vertex buffers ${(probe.vertexBytes / MB).toFixed(2)} MB (n_s + K(n) + K(n_s) are ${(probe.neededBytes / MB).toFixed(2)} MB); buffers left alive after it: ${probe.buffersLeftAlive}`,
  );
}

export function uploadTargets(result) {
  const { probe, model } = result;
  const pass = probe.covered && probe.indexBytes === 0 && probe.vertexBytes <= probe.neededBytes && probe.buffersLeftAlive === 0;
  return [
    {
      name: 'a probe in a plain mode uploads at most the attributes it needs, and frees them',
      measured: `${(probe.vertexBytes / MB).toFixed(2)} MB of ${(probe.neededBytes / MB).toFixed(2)} MB needed, index ${(probe.indexBytes / MB).toFixed(2)} MB, ${probe.buffersLeftAlive} buffers left, on ${model.triangleCount.toLocaleString('en')} triangles (the issue's 2M needs a PLY: not measured)`,
      pass,
    },
  ];
}
