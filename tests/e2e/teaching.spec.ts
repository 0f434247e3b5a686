/**
 * For teaching: the equations panel with the live values, touch (orbit and pinch) and a
 * layout that holds from a 320-px iframe to a 4K projector.
 */
import type { Frame, Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages, waitForPageUi, type Pixels } from './support/appPage.ts';

const equationsBody = (page: Page) => page.locator('.equations-panel__body');

test("equations: E opens the current mode's formula with the live lambda; it follows the settings, the mode and the edited side", async ({
  page,
}) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-blinn-phong&lambdaSharp=1.5&lambdaCurv=0.2&alpha=1.25');
  await expect(equationsBody(page)).toBeHidden();
  await page.keyboard.press('e');
  await expect(equationsBody(page)).toBeVisible();
  await expect(page.locator('.equations-panel h2')).toHaveText('Enhanced Blinn-Phong (Eq. 12)');
  await expect(equationsBody(page)).toContainText("n' = normalize(n + 1.50 (n − ns))");
  await expect(equationsBody(page)).toContainText('P = (0.200·|k|)1.25');

  await page.evaluate(() => window.shading.set({ lambdaSharp: 3.25 }));
  await expect(equationsBody(page)).toContainText("n' = normalize(n + 3.25 (n − ns))");
  await expect(equationsBody(page)).not.toContainText('1.50');

  await page.evaluate(() => window.shading.set({ mode: 'gooch' }));
  await expect(page.locator('.equations-panel h2')).toHaveText('Gooch (Eq. 14)');
  await expect(equationsBody(page)).toContainText('kcool = kblue + 0.25·kd');
  await expect(equationsBody(page)).not.toContainText("n' =");

  // a comparison: the panel names the side, and "edit side: left" shows the left side's own values
  await page.evaluate(() =>
    window.shading.set({ mode: 'enhanced-toon', compare: 'split', compareLeftMode: 'enhanced-toon', left: { lambdaSharp: 0.75 } }),
  );
  await expect(page.locator('.equations-panel h2')).toHaveText('Enhanced toon (Eq. 13) — right side');
  await expect(equationsBody(page)).toContainText('normalize(n + 3.25 (n − ns))');
  const compareFolder = page.locator('.lil-gui .lil-title', { hasText: /^Compare$/ });
  await compareFolder.click();
  await page.locator('.lil-controller', { hasText: 'edit side' }).locator('select').selectOption('left');
  await expect(page.locator('.equations-panel h2')).toHaveText('Enhanced toon (Eq. 13) — left side');
  await expect(equationsBody(page)).toContainText('normalize(n + 0.75 (n − ns))');

  // closable: E again, the header button, and the panel's button all toggle it
  await page.keyboard.press('e');
  await expect(equationsBody(page)).toBeHidden();
  await page.locator('.equations-panel__toggle').click();
  await expect(equationsBody(page)).toBeVisible();
  await page.locator('.lil-controller', { hasText: 'equations (E)' }).locator('button').click();
  await expect(equationsBody(page)).toBeHidden();
});

test('every control of the panel has a tooltip, the Compare ones included', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000');
  await page.locator('.lil-gui.lil-root').waitFor();
  const untitled = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.lil-gui .lil-controller')]
      .filter((controller) => (controller.title ?? '').trim().length < 12)
      .map((controller) => controller.querySelector('.lil-name')?.textContent ?? '?'),
  );
  expect(untitled).toEqual([]);
  const titles = await page.evaluate(() =>
    Object.fromEntries(
      [...document.querySelectorAll<HTMLElement>('.lil-gui .lil-controller')].map((c) => [
        c.querySelector('.lil-name')?.textContent ?? '',
        c.title,
      ]),
    ),
  );
  expect(titles['edit side']).toContain('left side');
  expect(titles['left = right']).toContain('follows the right side');
  expect(titles['difference gain']).toContain('luminance of right minus left');
  expect(titles['lambda sharpen']).toContain("n' = normalize(n + lambda (n - n_s))");
  expect(titles['lambda curvature']).toContain('P = (lambda |k|)^alpha');
});

// ---------------------------------------------------------------- touch

/** Share of pixels that are not the background (the corner pixel's colour). */
function modelCoverage(pixels: Pixels): number {
  const background = [pixels.data[0], pixels.data[1], pixels.data[2]];
  let covered = 0;
  for (let i = 0; i < pixels.data.length; i += 4) {
    if (
      Math.abs(pixels.data[i] - background[0]) +
        Math.abs(pixels.data[i + 1] - background[1]) +
        Math.abs(pixels.data[i + 2] - background[2]) >
      6
    )
      covered++;
  }
  return covered / (pixels.data.length / 4);
}

test.describe('touch', () => {
  test.use({ hasTouch: true, viewport: { width: 600, height: 600 } });

  type Point = { x: number; y: number };
  async function touchGesture(page: Page, from: Point[], to: Point[], steps = 8): Promise<void> {
    const cdp = await page.context().newCDPSession(page);
    const at = (t: number) =>
      from.map((p, i) => ({ x: p.x + (to[i].x - p.x) * t, y: p.y + (to[i].y - p.y) * t, id: i, radiusX: 4, radiusY: 4, force: 1 }));
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
    for (let step = 1; step <= steps; step++) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(step / steps) });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await cdp.detach();
    await page.evaluate(() => window.shading.ready());
  }

  test('one finger orbits: azimuth and elevation change, and so does the picture', async ({ page }) => {
    await openApp(page, 'model=bumpy&mode=enhanced-gooch');
    const before = await page.evaluate(() => window.shading.get());
    const picture = await snapshotPixels(page);
    await touchGesture(page, [{ x: 300, y: 300 }], [{ x: 390, y: 250 }]);
    const after = await page.evaluate(() => window.shading.get());
    // OrbitControls turns 2 pi per canvas height: 90 px of 600 is 54 degrees, 50 px is 30
    expect(Math.abs(after.cameraAzimuth - before.cameraAzimuth)).toBeGreaterThan(40);
    expect(Math.abs(after.cameraElevation - before.cameraElevation)).toBeGreaterThan(20);
    expect(after.cameraDistance).toBeCloseTo(before.cameraDistance, 6);
    expect(compareImages(picture, await snapshotPixels(page), 8).differingFraction).toBeGreaterThan(0.05);
    // a drag is not a tap: no pixel probe opened
    await expect(page.locator('.pixel-probe')).toBeHidden();
  });

  test('two fingers pinching out zoom in: the camera comes closer and the model covers more pixels', async ({ page }) => {
    // from afar, so that zooming in has room before the sphere fills the picture
    await openApp(page, 'model=sphere&tessellation=10000&mode=lambert&cameraDistance=8');
    const before = await page.evaluate(() => window.shading.get().cameraDistance);
    const coverageBefore = modelCoverage(await snapshotPixels(page));
    await touchGesture(
      page,
      [
        { x: 250, y: 300 },
        { x: 350, y: 300 },
      ],
      [
        { x: 200, y: 300 },
        { x: 400, y: 300 },
      ],
    );
    const after = await page.evaluate(() => window.shading.get());
    const coverageAfter = modelCoverage(await snapshotPixels(page));
    // the fingers' distance doubled: OrbitControls divides the distance by that ratio
    expect(after.cameraDistance).toBeLessThan(before * 0.75);
    // the sphere's image grows with 1/distance: its area about fourfold
    expect(coverageAfter).toBeGreaterThan(coverageBefore * 2.5);
    // and pinching did not orbit
    expect(Math.abs(after.cameraAzimuth)).toBeLessThan(1);
  });

  test('a tap probes the pixel under the finger', async ({ page }) => {
    await openApp(page, 'model=sphere&tessellation=10000&mode=enhanced-blinn-phong');
    await page.touchscreen.tap(300, 300);
    await expect(page.locator('.pixel-probe')).toBeVisible();
    await expect(page.locator('.pixel-probe')).toContainText('Enhanced Blinn-Phong');
  });
});

// ---------------------------------------------------------------- layout

interface Box {
  name: string;
  left: number;
  top: number;
  right: number;
  bottom: number;
}
interface LayoutFacts {
  width: number;
  height: number;
  scrollWidth: number;
  canvas: Box;
  overlays: Box[];
  /** overlays whose content is wider than their box (cut off sideways) */
  clipped: string[];
  smallestText: { size: number; text: string };
}

/** What a viewer sees of the layout: the document's width, the canvas, each shown overlay's box, the smallest text. */
async function layoutFacts(frame: Page | Frame): Promise<LayoutFacts> {
  return frame.evaluate(() => {
    const OVERLAYS =
      '.lesson, .equations-panel__toggle, .equations-panel__body, .pixel-probe, .curvature-legend, .model-status, .compare-label, .lil-gui.lil-root, .shortcut-help, .status-progress, .status-message, .status-notice, .panel-toggle';
    const shown = (e: Element) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
    const box = (e: Element, name: string) => {
      const r = e.getBoundingClientRect();
      return { name, left: r.left, top: r.top, right: r.right, bottom: r.bottom };
    };
    const elements = [...document.querySelectorAll(OVERLAYS)].filter(shown);
    const nameOf = (e: Element) =>
      e.className.toString().split(' ')[0] +
      (e.classList.contains('compare-label--left') ? '--left' : e.classList.contains('compare-label--right') ? '--right' : '');
    let smallest = { size: Infinity, text: '' };
    for (const root of elements) {
      for (const element of [root, ...root.querySelectorAll('*')]) {
        // lil-gui's <select> is see-through over its own display of the value
        if (!shown(element) || getComputedStyle(element).opacity === '0') continue;
        const ownText = [...element.childNodes]
          .filter((n) => n.nodeType === Node.TEXT_NODE)
          .map((n) => n.textContent ?? '')
          .join('')
          .trim();
        const text = element instanceof HTMLInputElement || element instanceof HTMLSelectElement ? element.value : ownText;
        if (!text) continue;
        const size = parseFloat(getComputedStyle(element).fontSize);
        if (size < smallest.size) smallest = { size, text };
      }
    }
    const canvas = document.getElementById('viewport')!;
    return {
      width: window.innerWidth,
      height: window.innerHeight,
      scrollWidth: Math.max(document.documentElement.scrollWidth, document.body.scrollWidth),
      canvas: box(canvas, 'canvas'),
      overlays: elements.map((e) => box(e, nameOf(e))),
      clipped: elements.filter((e) => e.scrollWidth > e.clientWidth + 1 && getComputedStyle(e).overflowX !== 'visible').map(nameOf),
      smallestText: smallest,
    };
  });
}

/** Everything a viewer must be able to see: checked once per state, all problems reported together. */
function layoutProblems(facts: LayoutFacts, label: string, options: { modal?: string[] } = {}): string[] {
  const problems: string[] = [];
  const { width, height } = facts;
  if (facts.scrollWidth > width) problems.push(`${label}: document ${facts.scrollWidth} px wide in a ${width} px viewport`);
  const c = facts.canvas;
  if (Math.abs(c.left) > 0.5 || Math.abs(c.top) > 0.5 || Math.abs(c.right - width) > 0.5 || Math.abs(c.bottom - height) > 0.5) {
    problems.push(`${label}: canvas ${c.left},${c.top}-${c.right},${c.bottom} does not fill ${width}x${height}`);
  }
  for (const o of facts.overlays) {
    if (o.left < -0.5 || o.top < -0.5 || o.right > width + 0.5 || o.bottom > height + 0.5) {
      problems.push(
        `${label}: ${o.name} ${Math.round(o.left)},${Math.round(o.top)}-${Math.round(o.right)},${Math.round(o.bottom)} leaves the ${width}x${height} viewport`,
      );
    }
  }
  // the shortcut list is modal (dismissed with ? or Escape): it may cover the rest meanwhile
  const tiled = facts.overlays.filter((o) => !(options.modal ?? []).includes(o.name));
  for (let i = 0; i < tiled.length; i++) {
    for (let j = i + 1; j < tiled.length; j++) {
      const a = tiled[i];
      const b = tiled[j];
      const overlapX = Math.min(a.right, b.right) - Math.max(a.left, b.left);
      const overlapY = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
      if (overlapX > 0.5 && overlapY > 0.5)
        problems.push(`${label}: ${a.name} and ${b.name} overlap by ${Math.round(overlapX)}x${Math.round(overlapY)} px`);
    }
  }
  if (facts.clipped.length) problems.push(`${label}: cut off sideways: ${facts.clipped.join(', ')}`);
  return problems;
}

const OBJ_TETRAHEDRON = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 0 0 1', 'f 1 3 2', 'f 1 2 4', 'f 1 4 3', 'f 2 3 4'].join('\n');

/**
 * Walks the app through the states a lesson uses (loaded model, curvature legend,
 * split comparison, equations, pixel probe, panel, shortcut list) and collects the layout's
 * problems in each, with the smallest text seen.
 */
async function walkThroughStates(
  page: Page,
  frame: Page | Frame,
  label: string,
): Promise<{ problems: string[]; smallestText: number; smallestAt: string }> {
  const problems: string[] = [];
  let smallestText = Infinity;
  let smallestAt = '';
  const check = async (state: string, options: { modal?: string[] } = {}) => {
    await frame.evaluate(() => window.shading.ready());
    await frame.evaluate(() => new Promise(requestAnimationFrame));
    const facts = await layoutFacts(frame);
    problems.push(...layoutProblems(facts, `${label} ${state}`, options));
    if (facts.smallestText.size < smallestText) {
      smallestText = facts.smallestText.size;
      smallestAt = `${label} ${state}: "${facts.smallestText.text.slice(0, 40)}"`;
    }
    return facts;
  };
  const { width, height } = await frame.evaluate(() => ({ width: window.innerWidth, height: window.innerHeight }));

  await frame
    .locator('.model-file-input')
    .setInputFiles({ name: 'tetrahedron.obj', mimeType: 'text/plain', buffer: Buffer.from(OBJ_TETRAHEDRON) });
  await expect(frame.locator('.model-status')).toContainText('tetrahedron.obj');
  await frame.evaluate(() => window.shading.set({ mode: 'enhanced-curvature', compare: 'split', splitPosition: 0.5 }));
  await expect(frame.locator('.curvature-legend')).toBeVisible();
  await check('legend, labels, model status');

  // a model on its way: the progress bar takes its place in the bottom bar, clear of the rest
  type Held = { __shadingTestHooks?: { smoothingReply?: Promise<unknown> }; __releaseSmoothing?: () => void };
  await frame.evaluate(() => {
    const held = window as unknown as Held;
    held.__shadingTestHooks = { smoothingReply: new Promise<void>((release) => (held.__releaseSmoothing = release)) };
    void window.shading.set({ model: 'torus' });
  });
  await expect(frame.locator('.status-progress')).toBeVisible();
  problems.push(...layoutProblems(await layoutFacts(frame), `${label} model preparing`));
  await frame.evaluate(() => {
    const held = window as unknown as Held;
    held.__releaseSmoothing?.();
    delete held.__shadingTestHooks;
    return window.shading.ready();
  });
  await expect(frame.locator('.status-progress')).toBeHidden();

  await page.keyboard.press('e');
  await expect(frame.locator('.equations-panel__body')).toBeVisible();
  await check('equations open');

  await frame.evaluate(([x, y]) => window.shading.probe(x, y), [width / 2 + 2, height / 2]);
  await expect(frame.locator('.pixel-probe')).toBeVisible();
  await check('pixel probe open');

  // the panel, folded open (on a phone this folds the equations and the probe away)
  const panelTitle = frame.locator('.lil-gui.lil-root > .lil-title');
  if (await panelTitle.count()) {
    if ((await panelTitle.getAttribute('aria-expanded')) !== 'true') await panelTitle.click();
    // lil-gui starts its fold animation in the next animation frame and marks the root with
    // lil-transition until the animation has ended
    await frame.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    await expect(frame.locator('.lil-gui.lil-root')).not.toHaveClass(/lil-transition/);
    await check('panel open');
  }

  await page.keyboard.press('?');
  await expect(frame.locator('.shortcut-help')).toBeVisible();
  await check('shortcut list', { modal: ['shortcut-help'] });
  await page.keyboard.press('?');
  return { problems, smallestText, smallestAt };
}

const VIEWPORTS = [
  { width: 320, height: 480 },
  { width: 375, height: 667 },
  { width: 768, height: 1024 },
  { width: 1280, height: 800 },
  { width: 1920, height: 1080 },
  { width: 3840, height: 2160 },
];

test('layout from 320 px to 4K: no sideways scrolling, the canvas fills the window, overlays inside and apart, text readable', async ({
  browser,
}, testInfo) => {
  test.setTimeout(600_000);
  const problems: string[] = [];
  const smallest: Record<string, { size: number; at: string }> = {};
  for (const viewport of VIEWPORTS) {
    const page = await browser.newPage({ viewport });
    const label = `${viewport.width}x${viewport.height}`;
    await openApp(page, 'model=bumpy&tessellation=20000');
    await page.locator('.lil-gui.lil-root').waitFor();
    const walk = await walkThroughStates(page, page, label);
    problems.push(...walk.problems);
    smallest[label] = { size: walk.smallestText, at: walk.smallestAt };
    if (viewport.width === 320 || viewport.width === 3840) {
      // the state with the most on screen in which nothing is folded away: legend, labels, status, equations
      await page.evaluate(() => window.shading.set({ mode: 'enhanced-blinn-phong' }));
      await page
        .locator('.equations-panel__body')
        .isVisible()
        .then((open) => (open ? null : page.keyboard.press('e')));
      await page.screenshot({ path: testInfo.outputPath(`layout-${label}.png`) });
    }
    await page.close();
  }
  expect(problems).toEqual([]);
  // at least 12 CSS px everywhere; on the 4K projector scaled with the screen (12 laptop pixels of 2.8 px)
  const sizes = Object.fromEntries(Object.entries(smallest).map(([label, { size }]) => [label, size]));
  testInfo.annotations.push({ type: 'smallest text (px)', description: JSON.stringify(smallest) });
  for (const [label, { size, at }] of Object.entries(smallest))
    expect(size, at).toBeGreaterThanOrEqual(label === '3840x2160' ? 30 : label === '1920x1080' ? 16 : 12);
  expect(sizes['3840x2160']).toBeGreaterThan(2.5 * sizes['1280x800']);
});

test('layout in a 320-px iframe: the app and the embed both fit the frame', async ({ page, baseURL }) => {
  test.setTimeout(300_000);
  await page.setViewportSize({ width: 900, height: 700 });
  const problems: string[] = [];
  for (const query of ['model=bumpy&tessellation=20000', 'embed=1&model=bumpy&tessellation=20000']) {
    // the host page is on the app's origin, as a course page embedding it would be
    await page.goto(new URL('./?model=sphere&tessellation=200', baseURL).href);
    await page.evaluate(
      (src) => {
        document.body.replaceChildren();
        document.body.style.overflow = 'auto';
        const frame = document.createElement('iframe');
        frame.src = src;
        frame.style.cssText = 'width: 320px; height: 480px; border: 0; display: block; margin: 20px;';
        document.body.append(frame);
      },
      new URL(`./?${query}`, baseURL).href,
    );
    const frame = page.frames().find((f) => f !== page.mainFrame())!;
    await frame.waitForFunction(() => window.shading !== undefined);
    await frame.evaluate(() => window.shading.ready());
    await waitForPageUi(frame, query.startsWith('embed'));
    expect(await frame.evaluate(() => window.innerWidth)).toBe(320);
    if (query.startsWith('embed')) {
      // the embed shows the canvas only until the gear opens the panel
      expect(await layoutFacts(frame).then((facts) => facts.overlays.map((o) => o.name))).toEqual(['panel-toggle']);
      await frame.locator('.panel-toggle').click();
      await frame.locator('.lil-gui.lil-root').waitFor();
    }
    await frame.locator('#viewport').click({ position: { x: 5, y: 470 } }); // keys go to the frame
    const walk = await walkThroughStates(page, frame, `iframe ${query}`);
    problems.push(...walk.problems);
    expect(walk.smallestText, walk.smallestAt).toBeGreaterThanOrEqual(12);
  }
  expect(problems).toEqual([]);
});

/** WCAG contrast of each text colour in the lesson card against its background composited over white (the worst case for light text). */
async function lessonContrast(page: Page): Promise<{ lowest: number; text: string; textSize: number }> {
  return page.evaluate(() => {
    const rgba = (css: string) => (css.match(/[\d.]+/g) ?? []).map(Number);
    const luminance = ([r, g, b]: number[]) => {
      const lin = (c: number) => ((c /= 255) <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
      return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
    };
    const card = document.querySelector('.lesson')!;
    const [br, bg, bb, ba = 1] = rgba(getComputedStyle(card).backgroundColor);
    const background = [br, bg, bb].map((c) => c * ba + 255 * (1 - ba));
    let lowest = { lowest: Infinity, text: '' };
    for (const element of card.querySelectorAll('*')) {
      if (!element.getClientRects().length || !element.textContent?.trim()) continue;
      const own = getComputedStyle(element).backgroundColor;
      const [r, g, b, a = 1] = rgba(own);
      const behind = a > 0 && own !== 'rgba(0, 0, 0, 0)' ? [r, g, b].map((c, i) => c * a + background[i] * (1 - a)) : background;
      const [L1, L2] = [luminance(rgba(getComputedStyle(element).color)), luminance(behind)].sort((x, y) => y - x);
      const ratio = (L1 + 0.05) / (L2 + 0.05);
      if (ratio < lowest.lowest) lowest = { lowest: ratio, text: element.textContent.trim().slice(0, 30) };
    }
    return { ...lowest, textSize: parseFloat(getComputedStyle(document.querySelector('.lesson__text')!).fontSize) };
  });
}

test('a lesson on a 1080p projector and a 375-px phone: step text >= 24 px on the projector, AA contrast, nothing overlaps at any step', async ({
  browser,
}) => {
  test.setTimeout(300_000);
  const problems: string[] = [];
  for (const viewport of [
    { width: 1920, height: 1080 },
    { width: 375, height: 667 },
  ]) {
    const page = await browser.newPage({ viewport, ...(viewport.width < 640 ? { isMobile: true, hasTouch: true } : {}) });
    const settled = async () => {
      await page.evaluate(() => window.shading.ready());
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      await expect(page.locator('.lil-gui.lil-root')).not.toHaveClass(/lil-transition/);
    };
    const checkStep = async (label: string) => {
      problems.push(...layoutProblems(await layoutFacts(page), label));
      const contrast = await lessonContrast(page);
      expect(contrast.lowest, `${label}: contrast of "${contrast.text}"`).toBeGreaterThanOrEqual(4.5);
      expect(contrast.textSize, label).toBeGreaterThanOrEqual(viewport.width === 1920 ? 24 : 16);
    };
    const panelTitle = page.locator('.lil-gui.lil-root > .lil-title');
    await openApp(page, 'lesson=method');
    const steps = Number((await page.locator('.lesson__counter').textContent())!.split('/')[1]);
    for (let step = 1; step <= steps; step++) {
      if (step > 1) await page.keyboard.press('PageDown');
      await expect(page.locator('.lesson')).toHaveAttribute('data-step', String(step));
      await settled();
      const label = `${viewport.width}x${viewport.height} step ${step}`;
      await checkStep(label);
      // the panel only where the step shows controls
      const controls = await page.evaluate(() => document.getElementById('app')!.classList.contains('lesson-controls'));
      await expect(page.locator('.lil-gui.lil-root'), label).toBeVisible({ visible: controls });
      if (controls && viewport.width < 640) {
        // the student opens the folded panel: the card folds to its bar below it, and comes back when the panel folds
        await panelTitle.click();
        await settled();
        await expect(panelTitle).toHaveAttribute('aria-expanded', 'true');
        problems.push(...layoutProblems(await layoutFacts(page), `${label} panel open`));
        await expect(page.getByRole('button', { name: /Next/ }), `${label} panel open`).toBeVisible({ visible: step < steps });
        await expect(page.locator('.lesson__text')).toBeHidden();
        await panelTitle.click();
        await settled();
        await expect(page.locator('.lesson__text')).toBeVisible();
      }
    }
    // a step with a figure (the curvature lesson's measured plot): loaded, inside the card, and the layout holds
    await page.evaluate(() => window.shading.set({ lesson: 'curvature', lessonStep: 5 }));
    await expect(page.locator('.lesson__figure img')).toBeVisible();
    await settled();
    const label = `${viewport.width}x${viewport.height} curvature step 5 (figure)`;
    await checkStep(label);
    const figure = await page.evaluate(() => {
      const card = document.querySelector('.lesson')!.getBoundingClientRect();
      const image = document.querySelector<HTMLImageElement>('.lesson__figure img')!;
      const box = image.getBoundingClientRect();
      return { naturalWidth: image.naturalWidth, width: box.width, left: box.left - card.left, right: card.right - box.right };
    });
    expect(figure.naturalWidth, label).toBeGreaterThan(0);
    expect(figure.left, `${label}: the figure inside the card`).toBeGreaterThanOrEqual(0);
    expect(figure.right, `${label}: the figure inside the card`).toBeGreaterThanOrEqual(0);
    // large enough to read: most of a phone's card, and on the projector near the figure's own 600 px
    expect(figure.width, label).toBeGreaterThan(viewport.width < 640 ? 300 : 500);
    await page.close();
  }
  expect(problems).toEqual([]);
});
