// npm run figures:lesson-screens [-- --base-url URL]
// The screenshots of docs/lessons.md, at the default settings, in Debian's Chromium on
// SwiftShader (phones as mobile, touch viewports):
//   docs/lessons/presenter-1920x1080.png       method step 8 on a 1920x1080 projector
//   docs/lessons/phone-375x667.png             method step 4 on a 375x667 phone (2x pixels)
//   docs/lessons/phone-panel-open-375x667.png  the same step, the panel's title tapped open
//   docs/lessons/figure-1920x1080.png          curvature step 5 (the measured figure) at 1920x1080
//   docs/lessons/phone-figure-375x667.png      the same step on the phone, the card scrolled to the figure's caption
// Without --base-url it builds the app and serves it with vite preview on a free port.
import { chromium } from '@playwright/test';
import { mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';
import { servedBuild } from './servedBuild.mjs';
import { installSettledEvaluate } from './settledEvaluate.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const i = process.argv.indexOf('--base-url');
const { baseUrl, preview } = await servedBuild(root, 'lesson-screens', i > 0 ? process.argv[i + 1] : null);
const outDir = resolve(root, 'docs/lessons');
mkdirSync(outDir, { recursive: true });

const PROJECTOR = { viewport: { width: 1920, height: 1080 }, deviceScaleFactor: 1 };
const phone = (deviceScaleFactor) => ({ viewport: { width: 375, height: 667 }, deviceScaleFactor, isMobile: true, hasTouch: true });
const SHOTS = [
  { file: 'presenter-1920x1080.png', query: 'lesson=method&lessonStep=8', context: PROJECTOR },
  { file: 'phone-375x667.png', query: 'lesson=method&lessonStep=4', context: phone(2) },
  { file: 'phone-panel-open-375x667.png', query: 'lesson=method&lessonStep=4', context: phone(1), openPanel: true },
  { file: 'figure-1920x1080.png', query: 'lesson=curvature&lessonStep=5', context: PROJECTOR, figure: true },
  { file: 'phone-figure-375x667.png', query: 'lesson=curvature&lessonStep=5', context: phone(1), figure: true, scrollToFigure: true },
];

const browser = await chromium.launch({ executablePath: chromiumPath, args: swiftShaderArgs });
await installSettledEvaluate(browser);
try {
  for (const shot of SHOTS) {
    const context = await browser.newContext(shot.context);
    const page = await context.newPage();
    page.on('pageerror', (error) => console.error(`[page error] ${error.message}`));
    await page.goto(new URL(`./?${shot.query}`, baseUrl).href);
    await page.waitForFunction(() => window.shading !== undefined, null, { timeout: 60_000 });
    const settled = async () => {
      await page.evaluate(() => window.shading.ready());
      await page.evaluate(() => new Promise((done) => window.requestAnimationFrame(() => window.requestAnimationFrame(done))));
      await page.waitForFunction(() => !document.querySelector('.lil-gui.lil-root')?.classList.contains('lil-transition'));
    };
    await page.waitForSelector('.lesson', { timeout: 20_000 });
    await settled();
    if (shot.figure) await page.locator('.lesson__figure img').waitFor({ state: 'visible' });
    if (shot.openPanel) {
      await page.locator('.lil-gui.lil-root > .lil-title').click();
      await settled();
    }
    if (shot.scrollToFigure) await page.locator('.lesson__figure').evaluate((figure) => figure.scrollIntoView({ block: 'end' }));
    await settled();
    const path = resolve(outDir, shot.file);
    await page.screenshot({ path });
    console.log(`wrote ${path}`);
    await context.close();
  }
} finally {
  await browser.close();
  preview?.kill();
}
