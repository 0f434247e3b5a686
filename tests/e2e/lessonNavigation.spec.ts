/**
 * Moving through a lesson: clicker keys, arrows (the view's own while it has focus), Home,
 * End, Esc, the browser's back button; the same picture whatever came before; teacher
 * lessons from an address, good and bad; and a host page driving an embedded lesson.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, snapshotPixels, compareImages, expectCleanConsole } from './support/appPage.ts';
import { servedOnSecondOrigin } from './support/secondOrigin.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';

test.use({ viewport: { width: 560, height: 420 } });

const step = (page: Page) => page.evaluate(() => window.shading.get().lessonStep);
const shown = (page: Page, n: number, of: number) => expect(page.locator('.lesson__counter')).toHaveText(`${n} / ${of}`);

async function press(page: Page, key: string, expected: number): Promise<void> {
  await page.keyboard.press(key);
  await expect(page.locator('.lesson')).toHaveAttribute('data-step', String(expected));
  await page.evaluate(() => window.shading.ready());
}

test('keys: PageDown/PageUp, Right/Left, Home/End; arrows orbit on the view; back keeps the lesson; Esc keeps the picture', async ({
  page,
}) => {
  // the methods lesson: one light model (the bunny) and one sigma for all its steps
  const log = await openApp(page, 'lesson=methods&lessonStep=2');
  await shown(page, 2, 5);
  await press(page, 'PageDown', 3);
  await press(page, 'PageUp', 2);
  await press(page, 'ArrowRight', 3);
  await press(page, 'ArrowLeft', 2);
  await press(page, 'End', 5);
  await press(page, 'Home', 1);
  await press(page, 'PageUp', 1); // stays at the first step

  // on the focused view the arrows orbit; the clicker keys still step
  await page.locator('#viewport').focus();
  const azimuth = await page.evaluate(() => window.shading.get().cameraAzimuth);
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => page.evaluate(() => window.shading.get().cameraAzimuth)).not.toBe(azimuth);
  expect(await step(page)).toBe(1);
  await press(page, 'PageDown', 2);

  // the browser's back button goes to the step before, still in the lesson
  await expect.poll(() => page.evaluate(() => location.search)).toContain('lessonStep=2');
  await page.goBack();
  await expect(page.locator('.lesson')).toHaveAttribute('data-step', '1');
  await page.evaluate(() => window.shading.ready());
  expect(await page.evaluate(() => window.shading.get().lesson)).toBe('methods');

  // Esc leaves the lesson and keeps the picture and its settings
  await press(page, 'End', 5);
  const before = await page.evaluate(() => window.shading.get());
  const picture = await snapshotPixels(page);
  await page.keyboard.press('Escape');
  await expect(page.locator('.lesson')).toHaveCount(0);
  await expect.poll(() => page.evaluate(() => window.shading.get().lesson)).toBe('');
  const after = await page.evaluate(() => window.shading.get());
  expect({ ...after, lesson: before.lesson, lessonStep: before.lessonStep }).toEqual(before);
  expect(compareImages(picture, await snapshotPixels(page), 2).differingFraction).toBeLessThan(0.001);
  await expect(page.locator('.lil-gui.lil-root')).toBeVisible(); // the panel is back
  expectCleanConsole(log);
});

test("a step's picture is the same whatever came before it, and its close button leaves it", async ({ page }) => {
  await openApp(page, 'lesson=methods&lessonStep=3');
  const direct = await snapshotPixels(page);
  await press(page, 'Home', 1);
  await page.evaluate(() => window.shading.set({ splitPosition: 0.2, mode: 'toon', lambdaSharp: 4 })); // a student's own changes
  await press(page, 'End', 5);
  await press(page, 'PageUp', 4);
  await press(page, 'PageUp', 3);
  expect(compareImages(direct, await snapshotPixels(page), 2).differingFraction).toBeLessThan(0.001);
  await page.getByRole('button', { name: /leave the lesson/ }).click();
  await expect(page.locator('.lesson')).toHaveCount(0);
  expect(await page.evaluate(() => window.shading.get().mode)).toBe('enhanced-blinn-phong');
});

test("a link's own settings go over its step's: a changed step's permalink reopens as it was", async ({ page }) => {
  await openApp(page, 'lesson=method&lessonStep=4&sigma=5');
  await shown(page, 4, 10);
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ mode: 'mask', sigma: 5, lessonStep: 4 });
  await press(page, 'PageDown', 5); // the next step is its own again
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ mode: 'enhanced-normal', sigma: DEFAULT_SETTINGS.sigma });
});

test("the handout: every step's picture, drawn from its own settings, with its text; the lesson's state stays", async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 600 }); // Print lesson is not offered on a phone
  const log = await openApp(page, 'lesson=methods&lessonStep=2&handout=1');
  const figures = page.locator('.lesson-handout figure');
  await expect(figures).toHaveCount(5);
  await expect(figures.nth(4)).toContainText('5. What changed, exactly');
  const sources = await page.locator('.lesson-handout img').evaluateAll((images) => images.map((image) => (image as HTMLImageElement).src));
  expect(sources.every((src) => src.startsWith('data:image/png'))).toBe(true);
  expect(new Set(sources).size, 'each step its own picture').toBe(5);
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ lessonStep: 2, compareLeftMode: 'radiance-scaling' });
  await page.getByRole('button', { name: 'Back to the lesson' }).click();
  await expect(page.locator('.lesson-handout')).toHaveCount(0);
  await page.getByRole('button', { name: /Print lesson/ }).click(); // again, from the card
  await expect(figures).toHaveCount(5);
  expectCleanConsole(log);
});

test("the handout carries a step's figure under its picture: the curvature lesson's measured plot", async ({ page }) => {
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 800, height: 600 });
  const log = await openApp(page, 'lesson=curvature&lessonStep=5&handout=1');
  await expect(page.locator('.lesson-handout > figure')).toHaveCount(5);
  const figure = page.locator('.lesson-handout > figure').nth(4).locator('.lesson-handout__figure');
  const image = figure.locator('img');
  await expect(image).toHaveAttribute('src', 'lessons/curvature-error-time.svg');
  await expect(image).toHaveAttribute('alt', /error against the frame time/);
  await expect.poll(() => image.evaluate((img: HTMLImageElement) => img.complete && img.naturalWidth)).toBeGreaterThan(0);
  await expect(figure.locator('figcaption')).toContainText('Measured by npm run figures:lesson');
  await expect(page.locator('.lesson-handout__figure')).toHaveCount(1); // the other steps have none
  expectCleanConsole(log);
});

test("a teacher lesson's figure that does not load says so in the card, naming the address; the step stays", async ({ page }) => {
  const lesson = {
    format: 'geometry-shading-lesson',
    version: 1,
    title: 'A figure',
    steps: [
      { title: 'A plot', text: 'One. Two.', settings: { model: 'sphere' }, figure: { src: 'lessons/missing.svg', alt: 'a missing plot' } },
    ],
  };
  await page.route('**/lessons/figure-lesson.json', (route) =>
    route.fulfill({ contentType: 'application/json', body: JSON.stringify(lesson) }),
  );
  await openApp(page, 'lesson=lessons/figure-lesson.json');
  await expect(page.locator('.lesson__figure-problem')).toHaveText('The figure lessons/missing.svg could not be loaded: a missing plot');
  await expect(page.locator('.lesson__title')).toHaveText('A plot');
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ lesson: 'lessons/figure-lesson.json', model: 'sphere' });
});

test('a teacher lesson from an address; bad lessons are refused with a message naming the step, and the state stays', async ({ page }) => {
  const log = await openApp(page, 'lesson=lessons/example.json');
  await shown(page, 1, 3);
  expect(await page.evaluate(() => window.shading.get().model)).toBe('torus');
  await page.getByRole('button', { name: /Next/ }).click();
  await shown(page, 2, 3);
  await page.evaluate(() => window.shading.ready());
  const state = await page.evaluate(() => window.shading.get());

  const bad = {
    format: 'geometry-shading-lesson',
    version: 1,
    title: 't',
    steps: [
      { title: 'a', text: 'b', settings: {} },
      { title: 'a', text: 'b', settings: { sigma: 99 } },
    ],
  };
  await page.route('**/bad-lesson.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(bad) }));
  await page.route('**/huge-lesson.json', (route) => route.fulfill({ contentType: 'application/json', body: 'x'.repeat(2 * 1024 * 1024) }));
  await page.route('**/markup-lesson.json', (route) =>
    route.fulfill({
      contentType: 'application/json',
      body: JSON.stringify({ ...bad, steps: [{ title: '<img src=x onerror=alert(1)>', text: 'b', settings: {} }] }),
    }),
  );
  for (const [address, message] of [
    ['bad-lesson.json', /step 2 "settings.sigma": 99 is outside \[0, 10\]/],
    ['huge-lesson.json', /above the limit/],
    ['markup-lesson.json', /step 1 "title" contains markup/],
  ] as const) {
    await page.evaluate((lesson) => window.shading.set({ lesson, lessonStep: 1 }), address);
    await expect(page.locator('.status-message').last()).toContainText(message);
    expect(await page.evaluate(() => window.shading.get()), `${address}: the state stays`).toEqual(state);
    await shown(page, 2, 3);
  }
  expect(await page.locator('img[src=x]').count()).toBe(0);

  // a step index out of range: the last step, with a message naming the step
  await page.evaluate(() => window.shading.set({ lessonStep: 40 }));
  await expect(page.locator('.status-message').last()).toContainText('step 40 does not exist (the lesson has 3 steps)');
  await shown(page, 3, 3);
  expect(await step(page)).toBe(3);
  expect(log.errors).toEqual([]);
});

const hostServer = servedOnSecondOrigin();

type Reply = { type: string; value?: { lesson: string; lessonStep: number }; lessonStep?: number; steps?: number; title?: string };
type Host = { send(m: object): Promise<Reply>; events: Reply[] };

test('an embed: the host starts a lesson at a step, hears lessonstep when the student moves, and can hide the navigation', async ({
  page,
  baseURL,
}) => {
  const open = async (hostQuery: string) => {
    const app = new URL('./index.html', baseURL).href;
    await page.goto(`${hostServer.origin}/embed-example.html?app=${encodeURIComponent(app)}${hostQuery}`);
    await page.waitForFunction(() => (window as unknown as { embedHost?: Host }).embedHost?.events.some((e) => e.type === 'ready'), null, {
      timeout: 60_000,
    });
  };
  const lessonEvents = () =>
    page.evaluate(() => (window as unknown as { embedHost: Host }).embedHost.events.filter((e) => e.type === 'lessonstep'));
  const frame = page.frameLocator('#figure');

  await open('');
  const reply = await page.evaluate(() =>
    (window as unknown as { embedHost: Host }).embedHost.send({ type: 'set', patch: { lesson: 'method', lessonStep: 4 } }),
  );
  expect(reply.value).toMatchObject({ lesson: 'method', lessonStep: 4, mode: 'mask' });
  await expect
    .poll(lessonEvents)
    .toContainEqual({ type: 'lessonstep', lesson: 'method', lessonStep: 4, steps: 10, title: 'The mask n − n_s' });
  await frame.getByRole('button', { name: /Next/ }).click(); // the student moves
  await expect.poll(lessonEvents).toContainEqual(expect.objectContaining({ type: 'lessonstep', lessonStep: 5 }));
  await expect(page.locator('#lesson-step')).toHaveText(/^5 \/ 10/);

  // the course page drives it: the embed shows the step but none of its own navigation
  await open('&lessonNav=1');
  await page.getByRole('button', { name: 'Next step ›' }).click();
  await expect(frame.locator('.lesson')).toHaveAttribute('data-step', '1');
  await page.getByRole('button', { name: 'Next step ›' }).click();
  await expect(frame.locator('.lesson')).toHaveAttribute('data-step', '2');
  await expect(page.locator('#lesson-step')).toHaveText(/^2 \/ 10/);
  await expect(frame.getByRole('button', { name: /Next|Back|leave the lesson/ })).toHaveCount(0);
  await expect(frame.locator('.lesson__counter')).toHaveText('2 / 10');
});
