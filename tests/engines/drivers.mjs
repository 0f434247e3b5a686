// One interface over the three drivers of the cross-engine smoke tier (scripts/engines.mjs):
// Chromium through Playwright, Firefox ESR through puppeteer-core (WebDriver BiDi), WebKitGTK's
// MiniBrowser through WebKitWebDriver and selenium-webdriver. Nothing is downloaded.
//   open(url)            navigates, collects uncaught errors from then on
//   run(fn, ...args)     runs fn(...args) in the page (awaited); args and result go as JSON
//   screenshot()         PNG bytes of the window
//   errors               uncaught page errors and console errors seen so far
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';
import puppeteer from 'puppeteer-core';
import { Builder } from 'selenium-webdriver';
import { chromiumPath, swiftShaderArgs } from '../../scripts/chromium.mjs';

export const WIDTH = 800;
export const HEIGHT = 600;
/** The longest a single page call may take (a model preparation in llvmpipe included). */
const CALL_TIMEOUT_MS = 90_000;

const FIREFOX = '/usr/bin/firefox-esr';
const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
const WEBKIT_DRIVER = '/usr/bin/WebKitWebDriver';

/** What each engine needs on this machine; null when it can run. */
export function missingBinary(engine) {
  const needed = { chromium: [chromiumPath ?? '/usr/bin/chromium'], firefox: [FIREFOX], webkit: [MINIBROWSER, WEBKIT_DRIVER] }[engine];
  return needed.find((path) => !existsSync(path)) ?? null;
}

/** The page-side wrapper: the result (or the error) comes back as one JSON string. */
function script(fn, args) {
  return `Promise.resolve().then(() => (${fn.toString()})(...${JSON.stringify(args)})).then(
    (value) => JSON.stringify({ value: value === undefined ? null : value }),
    (error) => JSON.stringify({ error: String(error && error.stack ? error.message + '\\n' + error.stack : error) }))`;
}

function decodeReply(text, name) {
  const reply = JSON.parse(text);
  if ('error' in reply) throw new Error(`in ${name}: ${reply.error}`);
  return reply.value;
}

function withTimeout(promise, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what}: no answer in ${CALL_TIMEOUT_MS / 1000} s`)), CALL_TIMEOUT_MS);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/** Page code run after each navigation where the driver reports no page errors itself. */
function collectErrorsInPage() {
  const seen = (window.__engineErrors = window.__engineErrors ?? []);
  window.addEventListener('error', (event) => seen.push(`uncaught: ${event.message}`));
  window.addEventListener('unhandledrejection', (event) => seen.push(`unhandled rejection: ${String(event.reason)}`));
}

export async function launch(engine, env) {
  if (engine === 'chromium') return launchChromium();
  if (engine === 'firefox') return launchFirefox(env);
  if (engine === 'webkit') return launchWebKit(env);
  throw new Error(`unknown engine ${engine}`);
}

async function launchChromium() {
  const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs, headless: true });
  const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT } });
  const errors = [];
  page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
  page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
  return {
    name: 'chromium',
    version: `Chromium ${browser.version()}`,
    errors,
    open: (url) => withTimeout(page.goto(url), `open ${url}`),
    run: async (fn, ...args) => decodeReply(await withTimeout(page.evaluate(script(fn, args)), fn.name || 'page call'), fn.name),
    screenshot: () => page.screenshot(),
    close: () => browser.close(),
  };
}

async function launchFirefox(env) {
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: false, // headless Firefox has no WebGL2 here; it draws on Mesa llvmpipe under Xvfb
    env,
    defaultViewport: { width: WIDTH, height: HEIGHT },
    protocolTimeout: CALL_TIMEOUT_MS + 10_000,
    timeout: CALL_TIMEOUT_MS, // the launch, on 2 busy cores
  });
  const page = await browser.newPage();
  await page.setViewport({ width: WIDTH, height: HEIGHT });
  const errors = [];
  page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
  page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
  return {
    name: 'firefox',
    version: `Firefox ${(await browser.version()).replace(/^firefox\//i, '')}`,
    errors,
    open: (url) => withTimeout(page.goto(url), `open ${url}`),
    run: async (fn, ...args) => decodeReply(await withTimeout(page.evaluate(script(fn, args)), fn.name || 'page call'), fn.name),
    screenshot: () => page.screenshot(),
    close: () => browser.close(),
  };
}

async function launchWebKit(env) {
  const port = env.WEBKIT_DRIVER_PORT;
  const server = spawn(WEBKIT_DRIVER, [`--port=${port}`], { env, stdio: ['ignore', 'ignore', 'pipe'] });
  let serverLog = '';
  server.stderr.on('data', (chunk) => (serverLog += chunk));
  const stop = () => server.exitCode === null && server.kill();
  try {
    await waitForHttp(`http://127.0.0.1:${port}/status`, 30_000);
    const capabilities = {
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
    };
    const driver = await withTimeout(
      new Builder().usingServer(`http://127.0.0.1:${port}`).withCapabilities(capabilities).build(),
      'starting MiniBrowser',
    );
    await driver.manage().setTimeouts({ script: CALL_TIMEOUT_MS, pageLoad: CALL_TIMEOUT_MS });
    const version = (await driver.getCapabilities()).get('browserVersion');
    const run = async (fn, ...args) =>
      decodeReply(
        await withTimeout(
          driver.executeAsyncScript(`const done = arguments[arguments.length - 1]; ${script(fn, args)}.then(done);`),
          fn.name || 'page call',
        ),
        fn.name,
      );
    const errors = [];
    const api = {
      name: 'webkit',
      version: `WebKitGTK ${version}`,
      errors,
      open: async (url) => {
        await withTimeout(driver.get(url), `open ${url}`);
        await run(collectErrorsInPage);
      },
      run: async (fn, ...args) => {
        const value = await run(fn, ...args);
        errors.push(...(await run(() => (window.__engineErrors ?? []).splice(0))));
        return value;
      },
      screenshot: async () => Buffer.from(await driver.takeScreenshot(), 'base64'),
      close: async () => {
        await driver.quit().catch(() => undefined);
        stop();
      },
    };
    // the window's outer size includes MiniBrowser's chrome: size it until the page is WIDTH x HEIGHT
    await api.open('about:blank');
    let rect = { width: WIDTH, height: HEIGHT };
    for (let attempt = 0; attempt < 3; attempt++) {
      await driver.manage().window().setRect(rect);
      const inner = await run(() => [window.innerWidth, window.innerHeight]);
      if (inner[0] === WIDTH && inner[1] === HEIGHT) return api;
      rect = { width: rect.width + WIDTH - inner[0], height: rect.height + HEIGHT - inner[1] };
    }
    await api.close();
    throw new Error(`MiniBrowser's page could not be sized to ${WIDTH}x${HEIGHT}`);
  } catch (error) {
    stop();
    throw new Error(`${error.message}${serverLog ? `\nWebKitWebDriver: ${serverLog.slice(-2000)}` : ''}`, { cause: error });
  }
}

async function waitForHttp(url, ms) {
  const until = Date.now() + ms;
  for (;;) {
    try {
      const response = await fetch(url);
      if (response.ok) return;
    } catch {}
    if (Date.now() > until) throw new Error(`${url} did not answer in ${ms / 1000} s`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}
