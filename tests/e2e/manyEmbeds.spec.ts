import type { Page, Frame } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { PNG } from 'pngjs';
import { readFileSync, readdirSync } from 'node:fs';
import { createServer } from 'node:http';
import { compareImages, waitForPageUi, type Pixels } from './support/appPage.ts';

// A course page: 24 embeds of the app (another origin) in a column, each a screen apart,
// scrolled through one by one. Chromium keeps 16 WebGL contexts per page process; embeds
// out of view must give theirs back, and show the same state and picture when they return.

// The host page comes from a server of its own (another port: another origin).
let HOST = '';
let hostHtml = '';
const hostServer = createServer((_, response) => {
  response.writeHead(200, { 'content-type': 'text/html' });
  response.end(hostHtml);
});
test.beforeAll(async () => {
  await new Promise<void>((done) => hostServer.listen(0, '127.0.0.1', done));
  HOST = `http://127.0.0.1:${(hostServer.address() as { port: number }).port}`;
});
test.afterAll(() => new Promise<void>((done) => hostServer.close(() => done())));

const MODELS = ['torus', 'sphere', 'capsule', 'ellipsoid', 'saddle', 'wave'] as const;
const MODES = ['enhanced-blinn-phong', 'toon', 'enhanced-gooch', 'curvature', 'lambert', 'enhanced-toon', 'normal', 'gooch'] as const;
const EMBEDS = Array.from({ length: 24 }, (_, i) => ({
  model: i === 5 ? 'bumpy' : MODELS[i % MODELS.length],
  mode: MODES[i % MODES.length],
  cameraAzimuth: (i * 15) % 180,
  cameraElevation: 10 + (i % 4) * 5,
}));
const BACKGROUND: [number, number, number] = [0x42, 0x75, 0xfa];

/** The host page, served on the second origin: its script answers window.many.ask(i, message). */
function hostPage(appBase: string, embeds = EMBEDS): string {
  const frames = embeds
    .map((e, i) => {
      const query = new URLSearchParams({
        embed: '1',
        origins: HOST,
        model: e.model,
        tessellation: '2000',
        mode: e.mode,
        cameraAzimuth: String(e.cameraAzimuth),
        cameraElevation: String(e.cameraElevation),
      });
      return `<section style="height: 640px"><h2>Figure ${i + 1}</h2><iframe id="f${i}" width="200" height="150" src="${appBase}index.html?${query}"></iframe></section>`;
    })
    .join('\n');
  return `<!doctype html><html><body style="margin:0">${frames}<script>
    const pending = new Map(); let nextId = 1; const ready = new Set(); const errors = [];
    const frames = [...document.querySelectorAll('iframe')];
    addEventListener('message', (event) => {
      const index = frames.findIndex((f) => f.contentWindow === event.source);
      if (event.data.type === 'ready') ready.add(index);
      if (event.data.type === 'error') errors.push(index + ': ' + event.data.message);
      const done = pending.get(event.data.id);
      if (done) { pending.delete(event.data.id); done(event.data); }
    });
    window.many = {
      ready, errors,
      ask: (i, message) => new Promise((resolve) => { const id = nextId++; pending.set(id, resolve); frames[i].contentWindow.postMessage({ ...message, id }, '${new URL(appBase).origin}'); }),
    };
  </script></body></html>`;
}

function decode(dataUrl: string): Pixels {
  const png = PNG.sync.read(Buffer.from(dataUrl.split(',')[1], 'base64'));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/**
 * Shares of the picture that are the model (opaque, not the background colour) and the
 * background. A lost context's snapshot is transparent black: neither.
 */
function pictureShares(pixels: Pixels): { model: number; background: number } {
  let model = 0,
    background = 0;
  for (let i = 0; i < pixels.data.length; i += 4) {
    if (pixels.data[i + 3] !== 255) continue;
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs(pixels.data[i + c] - BACKGROUND[c])));
    if (d > 24) model++;
    else background++;
  }
  const count = pixels.data.length / 4;
  return { model: model / count, background: background / count };
}

/** The model's share of a picture that shows the model on its background, else 0. */
function modelFraction(pixels: Pixels): number {
  const shares = pictureShares(pixels);
  return shares.background > 0.1 ? shares.model : 0;
}

/** Resident memory of this test's Chromium, in MB: the GPU process (SwiftShader's contexts) and all of it. */
function chromiumMemory(): { gpuMB: number; totalMB: number } | null {
  try {
    const parents = new Map<number, number>();
    for (const entry of readdirSync('/proc')) {
      if (!/^\d+$/.test(entry)) continue;
      try {
        const stat = readFileSync(`/proc/${entry}/stat`, 'utf8');
        parents.set(Number(entry), Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]));
      } catch {
        /* gone */
      }
    }
    const mine = new Set([process.pid]);
    for (let grew = true; grew;) {
      grew = false;
      for (const [pid, parent] of parents)
        if (mine.has(parent) && !mine.has(pid)) {
          mine.add(pid);
          grew = true;
        }
    }
    let gpu = 0,
      total = 0;
    for (const pid of mine) {
      if (pid === process.pid) continue;
      try {
        const cmdline = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
        if (!/chrom/i.test(cmdline)) continue;
        const rss = Number(/VmRSS:\s+(\d+)/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))?.[1] ?? 0) / 1024;
        total += rss;
        if (cmdline.includes('--type=gpu-process')) gpu += rss;
      } catch {
        /* gone */
      }
    }
    return { gpuMB: Math.round(gpu), totalMB: Math.round(total) };
  } catch {
    return null;
  }
}

async function liveContexts(frames: Frame[]): Promise<number> {
  let live = 0;
  for (const frame of frames) {
    live += await frame.evaluate(() => {
      const canvas = document.getElementById('viewport') as HTMLCanvasElement | null;
      const gl = canvas?.getContext('webgl2');
      return gl && !gl.isContextLost() ? 1 : 0;
    });
  }
  return live;
}

async function embedFrames(page: Page): Promise<Frame[]> {
  return Promise.all(EMBEDS.map(async (_, i) => (await page.locator(`#f${i}`).elementHandle())!.contentFrame().then((f) => f!)));
}

test('24 embeds on one page, scrolled through: each shows its model and keeps its state, also when scrolled back', async ({
  page,
  baseURL,
}) => {
  test.setTimeout(420_000);
  const started = Date.now();
  const consoleLost: string[] = [];
  const uncaught: string[] = [];
  page.on('console', (m) => {
    if (/context.*lost|too many active webgl/i.test(m.text())) consoleLost.push(m.text());
  });
  page.on('pageerror', (e) => uncaught.push(e.message));
  hostHtml = hostPage(new URL('./', baseURL!).href);
  await page.goto(`${HOST}/many-embeds.html`);
  // off-screen cross-origin frames get no animation frames: each is awaited once it is shown
  await expect.poll(() => page.frames().length, { timeout: 60_000 }).toBe(EMBEDS.length + 1);
  const frames = await embedFrames(page);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const heapMB = async () => {
    const { metrics } = await cdp.send('Performance.getMetrics');
    return Math.round((metrics.find((m) => m.name === 'JSHeapUsedSize')?.value ?? NaN) / 2 ** 20);
  };

  const ask = (i: number, message: object) =>
    page.evaluate(
      ([index, m]) =>
        (window as unknown as { many: { ask(i: number, m: object): Promise<{ type: string; value?: any; message?: string }> } }).many.ask(
          index,
          m,
        ),
      [i, message] as const,
    );
  const firstPictures: Pixels[] = [];
  const rows: string[] = [];
  let maxLive = 0;
  const visit = async (i: number) => {
    await page.locator(`#f${i}`).scrollIntoViewIfNeeded();
    // its 'ready' (first frame drawn) says it listens; a message sent before would be lost
    await page
      .waitForFunction((index) => (window as unknown as { many: { ready: Set<number> } }).many.ready.has(index), i, { timeout: 60_000 })
      .catch(async (error) => {
        const seen = await page.evaluate(() => {
          const many = (window as unknown as { many: { ready: Set<number>; errors: string[] } }).many;
          return `ready ${[...many.ready].join(',')}; errors ${many.errors.join(' | ')}`;
        });
        throw new Error(`embed ${i + 1} sent no 'ready' (${seen}): ${error}`);
      });
    const snapshot = await ask(i, { type: 'snapshot' });
    expect(snapshot.type, `embed ${i + 1}: ${snapshot.message}`).toBe('result');
    const state = await ask(i, { type: 'get' });
    const pixels = decode(snapshot.value);
    const live = await liveContexts(frames);
    maxLive = Math.max(maxLive, live);
    return { pixels, state: state.value, live };
  };

  for (let i = 0; i < EMBEDS.length; i++) {
    const { pixels, state, live } = await visit(i);
    const fraction = modelFraction(pixels);
    expect(fraction, `embed ${i + 1} (${EMBEDS[i].model}, ${EMBEDS[i].mode}) shows its model`).toBeGreaterThan(0.05);
    expect(state).toMatchObject({ ...EMBEDS[i], tessellation: 2000 });
    firstPictures.push(pixels);
    const memory = chromiumMemory();
    rows.push(
      `embed ${String(i + 1).padStart(2)}  model ${(100 * fraction).toFixed(0).padStart(3)} %  live contexts ${String(live).padStart(2)}  JS heap ${await heapMB()} MB  Chromium RSS ${memory ? `${memory.totalMB} MB (GPU process ${memory.gpuMB} MB)` : 'n/a'}`,
    );
  }
  // back up to the first ones, which a page of 24 used to leave blank: the same picture
  for (let i = 7; i >= 0; i--) {
    const { pixels, state } = await visit(i);
    expect(state).toMatchObject(EMBEDS[i]);
    expect(compareImages(firstPictures[i], pixels, 2).differingFraction, `embed ${i + 1} scrolled back`).toBeLessThan(0.001);
  }
  // how long each came back took, in the embed's own clock (performance.measure by the app)
  const restores = (
    await Promise.all(frames.map((f) => f.evaluate(() => performance.getEntriesByName('shading: context restored').map((e) => e.duration))))
  ).flat();
  restores.sort((a, b) => a - b);
  const median = restores[Math.floor(restores.length / 2)];
  console.log(`[many embeds] ${rows.join('\n[many embeds] ')}`);
  console.log(
    `[many embeds] ${restores.length} context restores: median ${median?.toFixed(0)} ms, max ${restores.at(-1)?.toFixed(0)} ms (shared 2-core machine, SwiftShader; not asserted)`,
  );
  console.log(
    `[many embeds] most live contexts seen at once: ${maxLive}; console lines about lost contexts: ${consoleLost.length}; test took ${((Date.now() - started) / 1000).toFixed(0)} s`,
  );
  expect(maxLive).toBeLessThanOrEqual(16);
  expect(uncaught).toEqual([]);
});

test('an embed whose context was taken away for good comes back with its picture once it is scrolled out and in again', async ({
  page,
  baseURL,
}) => {
  const uncaught: string[] = [];
  page.on('pageerror', (e) => uncaught.push(e.message));
  hostHtml = hostPage(new URL('./', baseURL!).href, EMBEDS.slice(0, 2));
  await page.goto(`${HOST}/`);
  await page.waitForFunction(() => (window as unknown as { many: { ready: Set<number> } }).many.ready.has(0), null, { timeout: 60_000 });
  const frame = (await (await page.locator('#f0').elementHandle())!.contentFrame())!;
  await waitForPageUi(frame, true); // what asks the context back on scrolling in is the UI's (src/app/embedVisibility.ts)
  const ask = (message: object) =>
    page.evaluate(
      (m) => (window as unknown as { many: { ask(i: number, m: object): Promise<{ type: string; value?: any }> } }).many.ask(0, m),
      message,
    );
  const before = decode((await ask({ type: 'snapshot' })).value);
  expect(modelFraction(before)).toBeGreaterThan(0.05);
  // the test plays the browser: it takes the context twice; the app asks it back once per showing
  const takeContext = () =>
    frame.evaluate(async () => {
      const canvas = document.getElementById('viewport') as HTMLCanvasElement;
      const lost = new Promise((resolve) => canvas.addEventListener('webglcontextlost', resolve, { once: true }));
      canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!.loseContext();
      await lost;
    });
  const restored = frame.evaluate(
    () => new Promise((resolve) => document.getElementById('viewport')!.addEventListener('webglcontextrestored', resolve, { once: true })),
  );
  await takeContext();
  await restored;
  await takeContext();
  await expect(frame.locator('.status-message').last()).toContainText('context was lost');
  const contextLost = () =>
    frame.evaluate(() => (document.getElementById('viewport') as HTMLCanvasElement).getContext('webgl2')!.isContextLost());
  expect(await contextLost()).toBe(true);
  // scrolled away and back: asked for again, and the picture is the one it had
  await page.locator('#f1').scrollIntoViewIfNeeded();
  await page.locator('#f0').scrollIntoViewIfNeeded();
  await expect.poll(contextLost, { timeout: 30_000 }).toBe(false);
  const after = decode((await ask({ type: 'snapshot' })).value);
  expect(compareImages(before, after, 2).differingFraction).toBeLessThan(0.001);
  expect(uncaught).toEqual([]);
});
