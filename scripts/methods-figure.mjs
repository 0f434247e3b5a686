// npm run figures:methods [-- --base-url URL]
// docs/methods-figure.png, the figure of docs/methods-compared.md: the app's own figure
// export, window.shading.exportFigure(1, 'methods'), from a 360x270 canvas at the default
// settings, in Debian's Chromium on SwiftShader. Without --base-url it builds the app and
// serves it with vite preview on a free port.
import { chromium } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { servedBuild } from './servedBuild.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const i = process.argv.indexOf('--base-url');
const { baseUrl, preview } = await servedBuild(root, 'methods-figure', i > 0 ? process.argv[i + 1] : null);
const out = resolve(root, 'docs/methods-figure.png');
const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
try {
  await installSettledEvaluate(browser);
  const page = await browser.newPage({ viewport: { width: 360, height: 270 }, deviceScaleFactor: 1 });
  page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
  await page.goto(baseUrl);
  await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 60_000 });
  await page.evaluate(() => window.shading.ready());
  const figure = await page.evaluate(async () => {
    const { fileName, width, height, dataUrl } = await window.shading.exportFigure(1, 'methods');
    return { fileName, width, height, dataUrl };
  });
  writeFileSync(out, Buffer.from(figure.dataUrl.replace(/^data:image\/png;base64,/, ''), 'base64'));
  console.log(`wrote ${out}: ${figure.width}x${figure.height} (${figure.fileName})`);
} finally {
  await browser.close();
  preview?.kill();
}
