/**
 * The built-in lessons (src/lessons/builtin/), walked with the clicker keys: every step
 * applies exactly its settings over the defaults, its URL reads back to the same settings,
 * and its picture shows what its text claims (a pixel fact per step, below).
 */
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, columnsDifference, compareImages, expectCleanConsole, type Pixels } from './support/appPage.ts';
import { checkLesson, type Lesson } from '../../src/lessons/lessonFormat.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { applyPatch } from '../../src/settings/validateSettings.ts';
import { settingsFromQuery } from '../../src/settings/urlState.ts';
import type { Settings } from '../../src/settings/Settings.ts';

// a small view: each step is drawn and read back several times on SwiftShader
test.use({ viewport: { width: 560, height: 420 } });

const lessonOf = (id: string): Lesson =>
  checkLesson(JSON.parse(readFileSync(new URL(`../../src/lessons/builtin/${id}.json`, import.meta.url), 'utf8'))).lesson!;

/** Statistics of the colour read-back over the covered pixels (float, 0..1). */
interface ColorFacts {
  covered: number;
  meanLuminance: number;
  maxLuminance: number;
  /** Mean |I - mean of its 8 neighbours| of luminance: fine-detail contrast. */
  localContrast: number;
  /** Share of covered pixels whose colour is further than 0.05 from grey 0.5 (the mask's "non-zero"). */
  offGrey: number;
  /** Share of covered pixels with blue >= 0.5 (a normal facing the viewer). */
  facing: number;
}

const colorFacts = (page: Page): Promise<ColorFacts> =>
  page.evaluate(async () => {
    const { width, height, data } = await window.shading.measure('color');
    const lum = new Float32Array(width * height);
    let covered = 0, sum = 0, max = 0, offGrey = 0, facing = 0; // prettier-ignore
    for (let i = 0; i < width * height; i++) {
      const [r, g, b, a] = [data[4 * i], data[4 * i + 1], data[4 * i + 2], data[4 * i + 3]];
      lum[i] = a === 1 ? 0.299 * r + 0.587 * g + 0.114 * b : NaN;
      if (a !== 1) continue;
      covered++;
      sum += lum[i];
      max = Math.max(max, lum[i]);
      if (Math.max(Math.abs(r - 0.5), Math.abs(g - 0.5), Math.abs(b - 0.5)) > 0.05) offGrey++;
      if (b >= 0.5) facing++;
    }
    let contrast = 0, counted = 0; // prettier-ignore
    for (let y = 1; y < height - 1; y++)
      for (let x = 1; x < width - 1; x++) {
        let around = 0;
        for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (dx || dy) around += lum[(y + dy) * width + x + dx];
        const value = Math.abs(lum[y * width + x] - around / 8);
        if (Number.isFinite(value)) {
          contrast += value;
          counted++;
        }
      }
    const n = Math.max(1, covered);
    return {
      covered: covered / (width * height),
      meanLuminance: sum / n,
      maxLuminance: max,
      localContrast: contrast / counted,
      offGrey: offGrey / n,
      facing: facing / n,
    };
  });

/** The curvature read-back: shares of convex and concave pixels, its median, and its 2x2-quad steps. */
const curvatureFacts = (page: Page) =>
  page.evaluate(async () => {
    const { width, height, data } = await window.shading.measure('curvature');
    const values: number[] = [];
    let within = 0, across = 0, pairs = 0; // prettier-ignore
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        if (data[i + 1] !== 1) continue;
        values.push(data[i]);
        // horizontal neighbours inside one 2x2 quad (x even) and across two (x odd), both valid
        if (x + 2 < width && data[i + 5] === 1 && data[i + 9] === 1 && x % 2 === 0) {
          within += Math.abs(data[i + 4] - data[i]);
          across += Math.abs(data[i + 8] - data[i + 4]);
          pairs++;
        }
      }
    values.sort((a, b) => a - b);
    const n = Math.max(1, values.length);
    return {
      convex: values.filter((v) => v > 0.5).length / n,
      concave: values.filter((v) => v < -0.5).length / n,
      median: values[Math.floor(n / 2)],
      quadSteps: across / Math.max(1e-9, within),
      pairs,
    };
  });

/** The settings a step must show: its patch over the defaults, with the lesson and the step. */
const expectedSettings = (id: string, lesson: Lesson, step: number): Settings =>
  applyPatch(applyPatch({ ...DEFAULT_SETTINGS }, lesson.steps[step - 1].settings), { lesson: id, lessonStep: step });

/** Opens step 1 by URL, then walks the lesson with PageDown; per step: settings, URL round trip, then `check`. */
async function walk(page: Page, id: string, check: (step: number, page: Page) => Promise<void>): Promise<void> {
  const lesson = lessonOf(id);
  const log = await openApp(page, `lesson=${id}`);
  for (let step = 1; step <= lesson.steps.length; step++) {
    if (step > 1) {
      await page.keyboard.press('PageDown');
      await expect(page.locator('.lesson')).toHaveAttribute('data-step', String(step));
    }
    await page.evaluate(() => window.shading.ready());
    await expect(page.locator('.lesson__counter')).toHaveText(`${step} / ${lesson.steps.length}`);
    const settings = await page.evaluate(() => window.shading.get());
    expect(settings, `${id} step ${step}: its settings`).toEqual(expectedSettings(id, lesson, step));
    // the address bar follows (step 1 is the default: not written)
    const fromUrl = () =>
      page.evaluate(() => window.location.search).then((search) => settingsFromQuery(search, { ...DEFAULT_SETTINGS }, () => {}));
    await expect.poll(fromUrl, { message: `${id} step ${step}: URL round trip` }).toEqual(settings);
    await expectFigure(page, lesson.steps[step - 1].figure, `${id} step ${step}`);
    await check(step, page);
  }
  expectCleanConsole(log);
}

/** A step's figure is shown, loaded, with its alt text and caption, and opens full size; a step without one shows none. */
async function expectFigure(page: Page, figure: Lesson['steps'][number]['figure'], label: string): Promise<void> {
  const image = page.locator('.lesson__figure img');
  if (!figure) {
    await expect(image, `${label}: no figure`).toHaveCount(0);
    return;
  }
  await expect(image, `${label}: its figure`).toBeVisible();
  await expect(image).toHaveAttribute('alt', figure.alt);
  await expect
    .poll(() => image.evaluate((img: HTMLImageElement) => img.complete && img.naturalWidth), { message: `${label}: loaded` })
    .toBeGreaterThan(0);
  if (figure.caption) await expect(page.locator('.lesson__figure figcaption')).toHaveText(figure.caption);
  await expect(page.locator('.lesson__figure a')).toHaveAttribute('href', figure.src);
  await expect(page.locator('.lesson__figure-problem')).toBeHidden();
}

test('the method lesson: each step shows its claim', async ({ page }) => {
  test.setTimeout(180_000);
  const facts = new Map<number, ColorFacts>();
  const pictures = new Map<number, Pixels>();
  await walk(page, 'method', async (step) => {
    facts.set(step, await colorFacts(page));
    pictures.set(step, await snapshotPixels(page));
    const f = facts.get(step)!;
    expect(f.covered, `step ${step}: the model is in view`).toBeGreaterThan(0.2);
    switch (step) {
      case 1: // Blinn-Phong: the highlights are where n mirrors the light (gone with ks 0)
        await page.evaluate(() => window.shading.set({ ks: 0 }));
        expect(f.maxLuminance).toBeGreaterThan((await colorFacts(page)).maxLuminance + 0.1);
        break;
      case 2: // the normals face the viewer: blue >= 0.5
        expect(f.facing).toBeGreaterThan(0.98);
        break;
      case 3: // n_s at sigma 5 is smoother than n
        expect(f.localContrast).toBeLessThan(0.7 * facts.get(2)!.localContrast);
        break;
      case 4: {
        // the mask is non-zero where the surface is curved, and grows with sigma
        expect(f.offGrey).toBeGreaterThan(0.3);
        await page.evaluate(() => window.shading.set({ sigma: 0.5 }));
        expect((await colorFacts(page)).offGrey).toBeLessThan(f.offGrey * 0.7);
        break;
      }
      case 5: // n' differs from n, and has more fine detail
        expect(compareImages(pictures.get(2)!, pictures.get(5)!, 8).differingFraction).toBeGreaterThan(0.1);
        expect(f.localContrast).toBeGreaterThan(1.2 * facts.get(2)!.localContrast);
        break;
      case 6: {
        const k = await curvatureFacts(page);
        expect(k.convex, 'convex parts').toBeGreaterThan(0.05);
        expect(k.concave, 'concave parts').toBeGreaterThan(0.05);
        await expect(page.locator('.pixel-probe')).toBeVisible(); // the step's probe point
        break;
      }
      case 7: {
        // G darkens where the surface bends: less light than with lambdaCurv 0
        await page.evaluate(() => window.shading.set({ lambdaCurv: 0 }));
        expect(f.meanLuminance).toBeLessThan(0.9 * (await colorFacts(page)).meanLuminance);
        await expect(page.locator('.equation-highlight').first()).toContainText('G(δ,P)');
        break;
      }
      case 8: // enhanced Blinn-Phong brings out the detail of step 1
        expect(f.localContrast).toBeGreaterThan(1.15 * facts.get(1)!.localContrast);
        break;
      case 9:
      case 10: {
        // side by side: plain on the left, enhanced on the right; Gooch is not toon
        const p = pictures.get(step)!;
        const half = p.width / 2;
        expect(compareHalves(p, half)).toBeGreaterThan(0.05);
        if (step === 10) expect(columnsDifference(pictures.get(9)!, p, 0, half)).toBeGreaterThan(40);
        break;
      }
    }
  });
});

/** Share of pixels that differ by more than 8 between the left half and the right half of a side-by-side view. */
function compareHalves(p: Pixels, half: number): number {
  let differing = 0;
  for (let y = 0; y < p.height; y++)
    for (let x = 0; x < half; x++) {
      const a = 4 * (y * p.width + x);
      const b = a + 4 * half;
      if (Math.max(...[0, 1, 2].map((c) => Math.abs(p.data[a + c] - p.data[b + c]))) > 8) differing++;
    }
  return differing / (half * p.height);
}

test('the curvature lesson: blocks, facets, the Hessian, the tensor and the exact sphere', async ({ page }) => {
  test.setTimeout(150_000);
  const quadSteps = new Map<number, number>();
  await walk(page, 'curvature', async (step) => {
    const k = await curvatureFacts(page);
    quadSteps.set(step, k.quadSteps);
    switch (step) {
      case 1:
        expect(k.convex).toBeGreaterThan(0.05);
        expect(k.concave).toBeGreaterThan(0.05);
        break;
      case 2: // the shape operator's 2x2 blocks: larger steps across quads than inside them
        expect(k.quadSteps).toBeGreaterThan(1.1);
        break;
      case 3: {
        // the Hessian's picture is its own, not the shape operator's, and has no quad steps
        expect(k.quadSteps).toBeLessThan(1.05);
        const before = await snapshotPixels(page);
        await page.evaluate(() => window.shading.set({ curvatureMethod: 'shape-operator' }));
        expect(compareImages(before, await snapshotPixels(page), 8).differingFraction).toBeGreaterThan(0.05);
        break;
      }
      case 4: // the per-vertex tensor at the same view: no blocks
        expect(k.quadSteps).toBeLessThan(1.05);
        expect(k.quadSteps).toBeLessThan(quadSteps.get(2)! - 0.08);
        break;
      case 5: {
        // the sphere's curvature x radius is 1
        expect(k.median).toBeGreaterThan(0.9);
        expect(k.median).toBeLessThan(1.1);
        await expect(page.locator('.lesson__link')).toHaveAttribute('href', 'report.html');
        // the report's result as a measured figure: its size and provenance are written in it
        const svg = await page.evaluate(() => fetch('lessons/curvature-error-time.svg').then((response) => response.text()));
        expect(svg).toContain('Pareto front');
        expect(svg).toMatch(/measured \d{4}-\d{2}-\d{2} by npm run figures:lesson/);
        expect(svg).toContain('renderer: ');
        break;
      }
    }
  });
});

test('the methods lesson: the left side of the split shows each peer method, the right side the paper', async ({ page }) => {
  test.setTimeout(150_000);
  const lesson = lessonOf('methods');
  await walk(page, 'methods', async (step, p) => {
    const shown = await snapshotPixels(p);
    const { compare, compareLeftMode = 'auto', ...rest } = lesson.steps[step - 1].settings;
    if (compare === 'difference') {
      expect(offGreyShare(shown)).toBeGreaterThan(0.02);
      return;
    }
    const leftMode: Settings['mode'] = compareLeftMode === 'auto' ? 'blinn-phong' : compareLeftMode;
    // the same view without the split, in the left side's mode and in the paper's
    const alone = async (mode: Settings['mode']) => {
      await p.evaluate((patch) => window.shading.set(patch), { ...rest, compare: 'off' as const, mode });
      return snapshotPixels(p);
    };
    const left = await alone(leftMode);
    const paper = await alone('enhanced-blinn-phong');
    const third = Math.floor(shown.width / 3); // well left of the divider at 1/2
    expect(meanDifference(shown, left, 0, third), `step ${step}: the left side is ${leftMode}`).toBeLessThan(1);
    expect(meanDifference(shown, paper, 0, third), `step ${step}: not the paper`).toBeGreaterThan(1);
    expect(meanDifference(shown, paper, shown.width - third, shown.width), `step ${step}: the right side is the paper`).toBeLessThan(1);
  });
});

function meanDifference(a: Pixels, b: Pixels, x0: number, x1: number): number {
  let sum = 0;
  for (let y = 0; y < a.height; y++)
    for (let x = x0; x < x1; x++)
      for (let c = 0; c < 3; c++) sum += Math.abs(a.data[4 * (y * a.width + x) + c] - b.data[4 * (y * a.width + x) + c]);
  return sum / (3 * a.height * (x1 - x0));
}

function offGreyShare(p: Pixels): number {
  let off = 0;
  for (let i = 0; i < p.data.length; i += 4)
    if (Math.max(Math.abs(p.data[i] - p.data[i + 1]), Math.abs(p.data[i + 1] - p.data[i + 2])) > 12) off++;
  return off / (p.data.length / 4);
}
