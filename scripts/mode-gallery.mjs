// One screenshot per mode of the canvas alone (the panel hidden), tiled into one sheet.
// Usage: node scripts/mode-gallery.mjs <base-url> <query> <out.png>
import { chromium } from '@playwright/test';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';
import { MODE_IDS } from './modeIds.mjs';
import { mkdtempSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { tmpdir } from 'node:os';

const [base, query, out] = process.argv.slice(2);
const modes = MODE_IDS;
const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
await installSettledEvaluate(browser);
const page = await browser.newPage({ viewport: { width: 480, height: 400 } });
page.on('console', (m) => {
  if (m.type() === 'error' || m.type() === 'warning') console.log(`[${m.type()}] ${m.text()}`);
});
await page.goto(`${base}?${query}`);
await page.waitForFunction(() => window.shading !== undefined);
const dir = mkdtempSync(join(tmpdir(), 'gallery-'));
const files = [];
for (const mode of modes) {
  await page.evaluate((m) => window.shading.set({ mode: m }), mode);
  await page.addStyleTag({ content: '.lil-gui { display: none !important; }' });
  const file = join(dir, `${mode}.png`);
  await page.screenshot({ path: file });
  files.push(file);
}
await browser.close();
execFileSync('node', [new URL('./contact-sheet.mjs', import.meta.url).pathname, out, '4', ...files]);
console.log(out);
