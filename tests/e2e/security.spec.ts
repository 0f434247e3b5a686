import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';

async function violations(page: Page, url: string): Promise<string[]> {
  await page.addInitScript(() => {
    (window as unknown as { cspViolations: string[] }).cspViolations = [];
    document.addEventListener('securitypolicyviolation', (event) => {
      (window as unknown as { cspViolations: string[] }).cspViolations.push(`${event.violatedDirective} ${event.blockedURI}`);
    });
  });
  await page.goto(url);
  await page.waitForFunction(() => 'shading' in window || 'curvatureReport' in window || 'embedHost' in window, null, { timeout: 60_000 });
  if (await page.evaluate(() => 'shading' in window)) await page.evaluate(() => window.shading.ready());
  return page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations);
}

test('the built app runs under its Content-Security-Policy: no eval, no inline scripts, no violations', async ({ page }) => {
  const html = await (await page.request.get('./')).text();
  const policy = html.match(/http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1] ?? '';
  expect(policy).toContain("script-src 'self'");
  expect(policy).not.toContain("'unsafe-eval'"); // 'wasm-unsafe-eval' (Draco's decoder) compiles WebAssembly only
  expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/); // every script is a file
  for (const path of ['./', './?embed=1', './?mode=curvature&curvatureMethod=hessian&compare=split', './report.html']) {
    expect(await violations(page, path), path).toEqual([]);
  }
});

test('markup in a file name, a URL parameter or a message is shown as text, never parsed', async ({ page }) => {
  await page.goto('./?model=javascript:alert(1)&mode=%3Cimg%20src=x%20onerror=alert(2)%3E');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  page.on('dialog', () => {
    throw new Error('a dialog opened');
  });
  const fileName = '<img src=x onerror="window.pwned=1">.obj';
  await page.locator('input[type=file]').setInputFiles({ name: fileName, mimeType: 'text/plain', buffer: Buffer.from('not a mesh') });
  await expect(page.locator('.status-message').last()).toContainText(fileName);
  expect(await page.evaluate(() => document.querySelectorAll('.status-messages img, .model-status img').length)).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { pwned?: number }).pwned)).toBeUndefined();
  await expect(page.locator('.status-message').first()).toContainText('javascript:');
});

test('the dev server serves the same policy and the app runs under it', async ({ page }) => {
  test.setTimeout(180_000);
  const port = await new Promise<number>((resolve) => {
    const server = createServer().listen(0, '127.0.0.1', () => {
      const address = server.address() as { port: number };
      server.close(() => resolve(address.port));
    });
  });
  const dev = spawn('node_modules/.bin/vite', ['--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'], {
    stdio: 'ignore',
  });
  try {
    const url = `http://127.0.0.1:${port}/`;
    for (let i = 0; i < 150; i++) {
      try {
        if ((await page.request.get(url)).ok()) break;
      } catch {
        await new Promise((r) => setTimeout(r, 200));
      }
    }
    const html = await (await page.request.get(url)).text();
    expect(html).toContain('Content-Security-Policy');
    expect(await violations(page, url)).toEqual([]);
  } finally {
    dev.kill();
  }
});
