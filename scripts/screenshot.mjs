// Screenshots of the app in headless Chromium on SwiftShader, for looking at what we build.
// Usage: node scripts/screenshot.mjs <url> <out.png> [width height]
import { chromium } from '@playwright/test';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';

const [url, out, width = '800', height = '600'] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
await installSettledEvaluate(browser);
const page = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
page.on('console', (m) => console.log(`[${m.type()}] ${m.text()}`));
page.on('pageerror', (e) => console.log(`[pageerror] ${e.message}`));
await page.goto(url);
await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 60000 });
await page.evaluate(() => window.shading.ready());
// the panel loads after the first frame: wait for it, so every shot shows the same page
await page.waitForSelector('.lil-gui', { timeout: 20000 }).catch(() => console.log('no panel within 20 s'));
await page.evaluate(() => window.shading.ready());
await page.screenshot({ path: out });
await browser.close();
