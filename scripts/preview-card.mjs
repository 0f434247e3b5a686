#!/usr/bin/env node
// npm run preview-card: draws the default scene at 1200x630 (the Open Graph card size) in
// Debian's Chromium on SwiftShader, with the app's title beside it, and writes
// public/preview-card.png, which index.html's og:image names. Run it when the default
// scene changes, and commit the picture.
import { spawn, execFileSync } from 'node:child_process';
import { createServer } from 'node:net';
import { chromium } from '@playwright/test';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';

const OUT = 'public/preview-card.png';
const freePort = () =>
  new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });

const port = await freePort();
const origin = `http://127.0.0.1:${port}/`;
execFileSync('node_modules/.bin/vite', ['build', '--outDir', 'dist-card', '--logLevel', 'warn'], { stdio: 'inherit' });
const preview = spawn(
  'node_modules/.bin/vite',
  ['preview', '--outDir', 'dist-card', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
  { stdio: 'ignore' },
);
const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
try {
  for (let tries = 0; !(await fetch(origin).catch(() => null))?.ok; tries++) {
    if (tries > 100) throw new Error(`vite preview did not answer on ${origin}`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  const context = await browser.newContext({ viewport: { width: 1200, height: 630 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(origin); // the default scene: no query
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  await page.locator('.lil-gui.lil-root').waitFor();
  // the default scene's view in the right two thirds, on its background colour; the title on the left
  const { background } = await page.evaluate(() => window.shading.get());
  await page.addStyleTag({
    content: `body { background: ${background} !important; }
      #app { left: 400px !important; }
      body > :not(#app, .card-title), #app > :not(#viewport) { visibility: hidden !important; }
      .card-title { position: fixed; left: 56px; top: 50%; transform: translateY(-50%); width: 440px; color: #fff;
        font: 700 46px/1.1 system-ui, sans-serif; text-shadow: 0 2px 12px rgb(0 0 0 / 0.5); }
      .card-title small { display: block; margin-top: 18px; font: 400 26px/1.3 system-ui, sans-serif; }`,
  });
  await page.evaluate(() => window.shading.ready()); // drawn at the new canvas size
  await page.evaluate(() => {
    const title = document.createElement('div');
    title.className = 'card-title';
    title.textContent = 'Geometry-based shading';
    const line = document.createElement('small');
    line.textContent = 'Shape depiction enhancement in WebGL2: sharpened normals, curvature, reflectance scaling';
    title.append(line);
    document.body.append(title);
  });
  await page.waitForFunction(() => window.shading.frames().showingStill); // the supersampled frame
  await page.screenshot({ path: OUT });
  console.log(`wrote ${OUT} (1200x630) from ${origin}`);
} finally {
  await browser.close();
  preview.kill();
}
