import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { createServer } from 'node:http';
import { writeFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { serveBuiltApp } from './support/staticServer.ts';
import { waitForPageUi } from './support/appPage.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';

// Hostile hosts and inputs for the embed API (issue 15, item 2): each test is one repro.
// embed-example.html is served from a second origin, so the app is cross-origin to its host.
let HOST = '';
let closeHost: () => Promise<void> = async () => undefined;
// and a server for host pages written here (sandboxed iframes)
let pageHtml = '';
const pageServer = createServer((_, response) => {
  response.writeHead(200, { 'content-type': 'text/html' });
  response.end(pageHtml);
});
let PAGES = '';
test.beforeAll(async () => {
  const server = await serveBuiltApp();
  HOST = server.origin;
  closeHost = server.close;
  await new Promise<void>((done) => pageServer.listen(0, '127.0.0.1', done));
  PAGES = `http://127.0.0.1:${(pageServer.address() as { port: number }).port}`;
});
test.afterAll(async () => {
  await closeHost();
  await new Promise<void>((done) => pageServer.close(() => done()));
});

type Reply = { type: string; id?: unknown; value?: any; message?: string };
type Host = { send(m: object): Promise<Reply>; postRaw(m: unknown, ms?: number): Promise<Reply | null>; events: Reply[] };

/** Console warnings and uncaught errors of the page and its frames. */
function watch(page: Page): { warnings: string[]; uncaught: string[] } {
  const log = { warnings: [] as string[], uncaught: [] as string[] };
  page.on('console', (m) => {
    if (m.type() === 'warning') log.warnings.push(m.text());
    if (m.type() === 'error' && /uncaught/i.test(m.text())) log.uncaught.push(m.text());
  });
  page.on('pageerror', (e) => log.uncaught.push(e.message));
  return log;
}

async function openHost(page: Page, baseURL: string, appQuery: string, { trust = true, waitReady = true } = {}): Promise<void> {
  const app = new URL(`./index.html${appQuery}`, baseURL).href;
  await page.goto(`${HOST}/embed-example.html?${trust ? '' : 'trust=0&'}app=${encodeURIComponent(app)}`);
  if (waitReady)
    await page.waitForFunction(() => (window as unknown as { embedHost?: Host }).embedHost?.events.some((e) => e.type === 'ready'), null, {
      timeout: 60_000,
    });
}

const host = (page: Page) => ({
  send: (m: object) => page.evaluate((message) => (window as unknown as { embedHost: Host }).embedHost.send(message), m),
});

test('origins= entries that are not origins are dropped with a warning, and the listed origins after them still hear the app', async ({
  page,
  baseURL,
}) => {
  const log = watch(page);
  // embed-example with trust=0 passes the app's own origins=: three non-origins, then this host
  await openHost(
    page,
    baseURL!,
    `?embed=1&origins=${encodeURIComponent(`http://a:99999,http://[,http://127.0.0.1:4332.evil.com,${HOST}`)}`,
    { trust: false },
  );
  const reply = await host(page).send({ type: 'set', patch: { mode: 'toon' } });
  expect(reply.type).toBe('result'); // the listed host may write
  expect(reply.value.mode).toBe('toon');
  for (const entry of ['http://a:99999', 'http://[', 'http://127.0.0.1:4332.evil.com']) {
    expect(
      log.warnings.some((w) => w.includes(`origins: "${entry}" is not an origin`)),
      entry,
    ).toBe(true);
  }
  expect(log.uncaught).toEqual([]);
});

test('a host whose origin is null may read (replies go to "*"), may not set (an error with its id), and gets nothing when origins= leaves it out', async ({
  page,
  baseURL,
}, testInfo) => {
  const log = watch(page);
  const app = (query: string) => new URL(`./index.html?embed=1${query}`, baseURL).href;
  // a file:// page has an opaque origin ("null"), as data: pages and sandboxed frames do (a
  // data: page may not frame a loopback address, and a sandbox would be inherited by the app)
  const openNullHost = async (src: string) => {
    const file = testInfo.outputPath(`null-host-${Date.now()}.html`);
    writeFileSync(
      file,
      `<iframe id="f" src="${src}" width="200" height="150"></iframe><script>
      window.replies = []; window.addEventListener('message', (e) => window.replies.push(e.data));
      window.ask = (m) => document.getElementById('f').contentWindow.postMessage(m, '*');
    </script>`,
    );
    await page.goto(pathToFileURL(file).href);
    expect(await page.evaluate(() => window.origin)).toBe('null');
  };
  const appFrame = () => page.frames().find((f) => f.url().startsWith(new URL(baseURL!).origin));

  await openNullHost(app(''));
  await page.waitForFunction(() => (window as unknown as { replies: Reply[] }).replies.some((r) => r.type === 'ready'), null, {
    timeout: 60_000,
  });
  await page.evaluate(() => {
    const w = window as unknown as { ask(m: object): void };
    w.ask({ type: 'get', id: 'read-1' });
    w.ask({ type: 'set', id: 'write-1', patch: { mode: 'toon' } });
  });
  await page.waitForFunction(
    () => (window as unknown as { replies: Reply[] }).replies.filter((r) => r.id !== undefined).length === 2,
    null,
    { timeout: 30_000 },
  );
  const replies = await page.evaluate(() => (window as unknown as { replies: Reply[] }).replies.filter((r) => r.id !== undefined));
  expect(replies.find((r) => r.id === 'read-1')).toMatchObject({ type: 'result', value: { mode: 'enhanced-blinn-phong' } });
  expect(replies.find((r) => r.id === 'write-1')).toMatchObject({ type: 'error' });
  expect(replies.find((r) => r.id === 'write-1')?.message).toContain('may read but not set');

  // origins= names someone else: the null host is ignored quietly (no reply, no exception)
  await openNullHost(app('&origins=https://allowed.example'));
  await expect.poll(() => appFrame() !== undefined, { timeout: 60_000 }).toBe(true);
  await appFrame()!.waitForFunction(() => window.shading !== undefined, null, { timeout: 60_000 });
  await appFrame()!.evaluate(() => window.shading.ready());
  await page.evaluate(() => (window as unknown as { ask(m: object): void }).ask({ type: 'get', id: 'ignored' }));
  // messages are delivered in order: once the app's frame has one posted after the host's, the host's was handled
  await appFrame()!.evaluate(
    () =>
      new Promise((resolve) => {
        window.addEventListener('message', resolve, { once: true });
        window.postMessage({ type: 'get' }, '*');
      }),
  );
  expect(await page.evaluate(() => (window as unknown as { replies: Reply[] }).replies.length)).toBe(0);
  expect(log.uncaught).toEqual([]);
});

test('inside sandbox="allow-scripts" the embed says which sandbox flags it needs; with allow-same-origin it runs', async ({
  page,
  baseURL,
}) => {
  const app = new URL('./index.html?embed=1', baseURL).href;
  pageHtml = `<!doctype html><iframe id="strict" sandbox="allow-scripts" src="${app}" width="400" height="300"></iframe>
    <iframe id="enough" sandbox="allow-scripts allow-same-origin" src="${app}" width="200" height="150"></iframe>`;
  await page.goto(`${PAGES}/`);
  const message = page.frameLocator('#strict').locator('.sandbox-message');
  await expect(message).toBeVisible({ timeout: 60_000 });
  await expect(message).toContainText('allow-scripts allow-same-origin');
  const enough = (await (await page.locator('#enough').elementHandle())!.contentFrame())!;
  await enough.waitForFunction(() => window.shading !== undefined, null, { timeout: 60_000 });
  await enough.evaluate(() => window.shading.ready());
  expect(await page.frameLocator('#enough').locator('.sandbox-message').count()).toBe(0);
});

const PROTOTYPE_KEYS = ['__proto__', 'constructor', 'toString', 'valueOf', 'hasOwnProperty'];

test('keys named like Object.prototype members are refused with the usual warning: set patches, ?preset= and URL keys', async ({
  page,
  baseURL,
}) => {
  const log = watch(page);
  const query = PROTOTYPE_KEYS.map((k) => `${k}=1`).join('&');
  await openHost(page, baseURL!, `?embed=1&preset=__proto__&${query}`);
  // structured clone keeps "__proto__" as an own key when the host builds it with JSON.parse
  const reply = await page.evaluate((keys) => {
    const patch = JSON.parse(`{${keys.map((k) => `"${k}": 2`).join(',')}, "sigma": 3}`);
    return (window as unknown as { embedHost: Host }).embedHost.send({ type: 'set', patch });
  }, PROTOTYPE_KEYS);
  expect(reply.value.sigma).toBe(3); // the valid part applies
  expect(log.warnings.some((w) => w.includes('unknown preset "__proto__" ignored'))).toBe(true);
  for (const key of PROTOTYPE_KEYS) {
    // once from the URL, once from the patch
    expect(log.warnings.filter((w) => w.includes(`unknown setting "${key}" ignored`)).length, key).toBe(2);
  }
  const frame = page.frames().find((f) => f.url().startsWith(new URL(baseURL!).origin))!;
  expect(
    await frame.evaluate(
      () =>
        Object.keys(Object.prototype).length + Object.getOwnPropertyNames(Object.prototype).filter((n) => /^\d|sigma|mode/.test(n)).length,
    ),
  ).toBe(0);
  expect(log.uncaught).toEqual([]);
});

test('binary payloads and oversized structures are refused before they are walked, and the refusal carries the id', async ({
  page,
  baseURL,
}) => {
  await openHost(page, baseURL!, '?embed=1');
  const results = await page.evaluate(async () => {
    const embedHost = (window as unknown as { embedHost: Host }).embedHost;
    const timed = async (m: object) => {
      const started = performance.now();
      const reply = await embedHost.send(m);
      return { ...reply, milliseconds: performance.now() - started };
    };
    const cyclic: Record<string, unknown> = { type: 'get' };
    cyclic.self = cyclic;
    return {
      typedArray: await timed({ type: 'set', patch: { sigma: 1 }, data: new Uint8Array(4_000_000) }),
      buffer: await timed({ type: 'set', patch: { sigma: 1 }, data: new ArrayBuffer(16 * 2 ** 20) }),
      bigArray: await timed({ type: 'set', patch: { sigma: 1 }, data: new Array(4_000_000).fill(0) }),
      longString: await timed({ type: 'get', data: 'x'.repeat(100_000) }),
      cyclic: await timed(cyclic),
      stillWorks: (await embedHost.send({ type: 'get' })).value.sigma,
    };
  });
  expect(results.typedArray.type).toBe('error');
  expect(results.typedArray.message).toContain('binary payloads');
  expect(results.buffer.message).toContain('binary payloads');
  expect(results.bigArray.message).toContain('larger than');
  expect(results.longString.message).toContain('larger than');
  expect(results.cyclic.message).toContain('cyclic');
  for (const reply of Object.values(results).filter((r) => typeof r === 'object')) expect(typeof (reply as Reply).id).toBe('number');
  expect(results.stillWorks).toBe(DEFAULT_SETTINGS.sigma); // none of the refused patches applied
  console.log(
    `[embed messages] refusal round trips (ms, shared machine, not asserted): ${Object.entries(results)
      .filter(([, r]) => typeof r === 'object')
      .map(([k, r]) => `${k} ${(r as { milliseconds: number }).milliseconds.toFixed(0)}`)
      .join(', ')}`,
  );
});

test('warnings name the real value (NaN, Infinity), a 100 KB model URL is shortened in the page, and 10,000 unknown URL parameters give a few warnings', async ({
  page,
  baseURL,
}) => {
  const log = watch(page);
  await openHost(page, baseURL!, '?embed=1');
  await page.evaluate(async () => {
    const embedHost = (window as unknown as { embedHost: Host }).embedHost;
    await embedHost.send({ type: 'set', patch: { sigma: NaN } });
    await embedHost.send({ type: 'set', patch: { sigma: -Infinity } });
  });
  expect(log.warnings.some((w) => w.includes('setting "sigma": NaN is not a finite number'))).toBe(true);
  expect(log.warnings.some((w) => w.includes('setting "sigma": -Infinity is not a finite number'))).toBe(true);
  expect(log.warnings.some((w) => w.includes('null is not a finite number'))).toBe(false);

  // a model URL of 100 KB (nothing listens on port 9: the download fails and says so). The
  // address bar cannot carry it (the preview server answers 431 to a 100 KB request line), so
  // it is dropped on the page as a link, which the app loads like ?model=<url>
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(
    (url) => {
      const transfer = new DataTransfer();
      transfer.setData('text/uri-list', url);
      document.getElementById('app')!.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    },
    `http://127.0.0.1:9/${'a'.repeat(100_000)}.obj`,
  );
  const status = page.locator('.status-message').last();
  await expect(status).toBeVisible({ timeout: 60_000 });
  const text = (await status.textContent()) ?? '';
  expect(text.length).toBeLessThan(1000);
  expect(text).toContain('aaaa');
  expect(text).toContain('…');

  // 10,000 unknown parameters: ten warnings and one that counts the rest. Such an address is
  // too long for the server (431), so the page reads it from history: a back step re-reads the query
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  await waitForPageUi(page, false); // the address bar's popstate handler is the UI's
  log.warnings.length = 0;
  const started = Date.now();
  await page.evaluate(async () => {
    history.pushState(null, '', `?${Array.from({ length: 10_000 }, (_, i) => `x${i}=1`).join('&')}`);
    history.pushState(null, '', '?mode=toon');
    const popped = new Promise((resolve) => window.addEventListener('popstate', resolve, { once: true }));
    history.back();
    await popped;
    await window.shading.ready();
  });
  const unknown = log.warnings.filter((w) => /unknown setting "x\d+"/.test(w));
  expect(unknown.length).toBe(10);
  expect(log.warnings.some((w) => w.includes('9990 more warnings like these not shown'))).toBe(true);
  console.log(`[embed messages] 10,000 unknown URL parameters read and drawn in ${Date.now() - started} ms (shared machine, not asserted)`);
  expect(log.uncaught).toEqual([]);
});

test('the contract: a reader origin that sends set gets an error with its id; an origin with no access gets nothing', async ({
  page,
  baseURL,
}) => {
  // no origins=: this host (another origin) may read, not write
  await openHost(page, baseURL!, '?embed=1', { trust: false });
  const refused = await host(page).send({ type: 'set', patch: { mode: 'toon' } });
  expect(refused.type).toBe('error');
  expect(typeof refused.id).toBe('number');
  expect(refused.message).toContain('may read but not set');
  expect((await host(page).send({ type: 'get' })).value.mode).toBe('enhanced-blinn-phong');

  // origins= lists someone else: no reply at all, not even an error
  await openHost(page, baseURL!, '?embed=1&origins=https://allowed.example', { trust: false, waitReady: false });
  const appFrame = page.frames().find((f) => f.url().startsWith(new URL(baseURL!).origin))!;
  await appFrame.waitForFunction(() => window.shading !== undefined, null, { timeout: 60_000 });
  await appFrame.evaluate(() => window.shading.ready());
  const silent = await page.evaluate(async () => {
    const embedHost = (window as unknown as { embedHost: Host }).embedHost;
    return { raw: await embedHost.postRaw({ type: 'set', patch: { mode: 'toon' } }, 3000), events: embedHost.events.length };
  });
  expect(silent).toEqual({ raw: null, events: 0 });
  expect(await appFrame.evaluate(() => window.shading.get().mode)).toBe('enhanced-blinn-phong');
});
