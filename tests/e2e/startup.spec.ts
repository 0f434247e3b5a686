import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { PNG } from 'pngjs';

// Issue 14, progressive first frame: the plain picture as soon as positions and normals
// exist, the enhanced one when n_s arrives; ready() resolves only once that is drawn.
// A test hook (GeometryWorkerClient) holds the smoothed normals back until the test lets go.

declare global {
  interface Window {
    __shadingTestHooks?: { smoothingReply?: Promise<unknown> };
    __releaseSmoothing?: () => void;
    __readyResolved?: boolean;
  }
}

/** 240 x 240 CSS pixels just left of the canvas centre (clear of the panel on the right and the overlays), RGBA. */
async function centre(page: Page): Promise<Uint8Array> {
  const box = (await page.locator('#viewport').boundingBox())!;
  const png = PNG.sync.read(
    await page.screenshot({ clip: { x: box.x + box.width / 2 - 260, y: box.y + box.height / 2 - 120, width: 240, height: 240 } }),
  );
  return new Uint8Array(png.data);
}

/**
 * Mean absolute difference (0-255) of the 8 x 8-pixel block means of two 240 x 240 crops:
 * blind to antialiasing (the still frame supersamples, the first frame may not be one),
 * not to shading.
 */
const meanDifference = (a: Uint8Array, b: Uint8Array) => {
  const size = 240;
  const block = 8;
  let sum = 0;
  let count = 0;
  for (let by = 0; by < size; by += block) {
    for (let bx = 0; bx < size; bx += block) {
      for (let c = 0; c < 3; c++) {
        let [ma, mb] = [0, 0];
        for (let y = by; y < by + block; y++) {
          for (let x = bx; x < bx + block; x++) {
            const i = 4 * (y * size + x) + c;
            ma += a[i];
            mb += b[i];
          }
        }
        sum += Math.abs(ma - mb) / (block * block);
        count++;
      }
    }
  }
  return sum / count;
};

test('the default scene shows a plain frame before n_s is ready; ready() waits for the enhanced frame', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.addInitScript(() => {
    window.__shadingTestHooks = { smoothingReply: new Promise<void>((release) => (window.__releaseSmoothing = release)) };
  });
  await page.goto('./'); // the default scene: enhanced Blinn-Phong on the bumpy shape
  await page.waitForFunction(() => performance.getEntriesByName('first-model-frame').length > 0 && window.shading !== undefined);
  await page.evaluate(() => {
    window.__readyResolved = false;
    void window.shading.ready().then(() => (window.__readyResolved = true));
  });
  const first = await centre(page);
  expect(await page.evaluate(() => window.shading.get().mode)).toBe('enhanced-blinn-phong');
  // n_s is held back, so ready() cannot have resolved
  expect(await page.evaluate(() => window.__readyResolved)).toBe(false);
  expect(await page.evaluate(() => window.shading.resources().attributes)).toEqual(['normal', 'position']);

  await page.evaluate(() => window.__releaseSmoothing!());
  await page.waitForFunction(() => window.__readyResolved === true);
  const enhanced = await centre(page);
  expect(await page.evaluate(() => window.shading.resources().attributes)).toContain('smoothNormal');

  // the first frame was plain Blinn-Phong of the same model and view, the final one is not
  await page.evaluate(() => window.shading.set({ mode: 'blinn-phong' }));
  const plain = await centre(page);
  const background = new Uint8Array(plain.length);
  expect(meanDifference(plain, background), 'the model covers the centre').toBeGreaterThan(20);
  const [firstToPlain, enhancedToPlain] = [meanDifference(first, plain), meanDifference(enhanced, plain)];
  console.log(`block-mean difference: first frame vs plain ${firstToPlain.toFixed(2)}, enhanced vs plain ${enhancedToPlain.toFixed(2)}`);
  expect(firstToPlain, 'first frame vs plain Blinn-Phong').toBeLessThan(1);
  expect(enhancedToPlain, 'enhanced vs plain').toBeGreaterThan(4 * firstToPlain + 2);
  expect(errors).toEqual([]);
});

// The orbit controls come in a chunk loaded after the first requested frame
// (src/app/lateModules.ts): a press before they exist is handed to them, so the drag orbits.
test('a drag begun before the orbit controls have loaded still orbits the camera', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  let release = () => {};
  const held = new Promise<void>((resolve) => (release = resolve));
  let requested = false;
  await page.route('**/lateModules-*.js', async (route) => {
    requested = true;
    await held;
    await route.continue();
  });
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  await expect.poll(() => requested).toBe(true);
  expect((await page.evaluate(() => window.shading.get())).cameraAzimuth).toBe(0);

  const box = (await page.locator('#viewport').boundingBox())!;
  const [x, y] = [box.x + box.width / 2 - 200, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  release(); // the controls arrive while the button is held
  // only a press the controls saw turns moves into an orbit: the held one, handed over
  let step = 0;
  await expect
    .poll(async () => {
      step += 10;
      await page.mouse.move(x + step, y);
      return (await page.evaluate(() => window.shading.get())).cameraAzimuth;
    })
    .not.toBe(0);
  await page.mouse.up();
  const { cameraAzimuth } = await page.evaluate(() => window.shading.get());
  expect(Math.abs(cameraAzimuth)).toBeGreaterThan(1);
  // moves without a press orbit nothing
  await page.mouse.move(x + step + 100, y);
  expect((await page.evaluate(() => window.shading.get())).cameraAzimuth).toBe(cameraAzimuth);
  expect(errors).toEqual([]);
});

// SwiftShader builds a program's machine code at its first draw; the requested program is
// drawn into one pixel at the start of a frame while the Worker prepares the model
// (render/compileEarly.ts). That frame then covers the pixel: nothing of it may show.
test('the early first draw of the requested program leaves no pixel on screen', async ({ page }) => {
  await page.addInitScript(() => {
    window.__shadingTestHooks = { smoothingReply: new Promise<void>((release) => (window.__releaseSmoothing = release)) };
  });
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined && performance.getEntriesByName('first-model-frame').length > 0);
  const parallel = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    return gl?.getExtension('KHR_parallel_shader_compile') != null;
  });
  test.skip(parallel, 'with KHR_parallel_shader_compile the driver links in parallel and no early draw is made');
  await page.waitForFunction(() => performance.getEntriesByName('shading: programs drawn').length > 0);
  // drawn inside a frame (whose own drawing then covers the pixel), never between frames
  const inFrame = await page.evaluate(() => {
    const at = performance.getEntriesByName('shading: programs drawn')[0].startTime;
    return performance
      .getEntriesByType('measure')
      .some((frame) => frame.name.startsWith('shading: frame') && frame.startTime <= at && at <= frame.startTime + frame.duration);
  });
  expect(inFrame).toBe(true);
  const box = (await page.locator('#viewport').boundingBox())!;
  const corner = PNG.sync.read(await page.screenshot({ clip: { x: box.x, y: box.y + box.height - 4, width: 4, height: 4 } }));
  const hex = await page.evaluate(() => window.shading.get().background);
  const expected = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  for (let p = 0; p < 16; p++)
    for (let c = 0; c < 3; c++) expect(Math.abs(corner.data[4 * p + c] - expected[c]), `pixel ${p} channel ${c}`).toBeLessThanOrEqual(2);
  await page.evaluate(() => window.__releaseSmoothing!());
  await page.evaluate(() => window.shading.ready());
});

// The viewer checks WebGL2 on the context it draws with: a probe context of its own cost a
// second context creation, the slowest step of a cold start on SwiftShader (issue 14).
test('the viewer opens one WebGL context, on its canvas', async ({ page }) => {
  await page.addInitScript(() => {
    const opened: string[] = [];
    (window as unknown as { __contexts: string[] }).__contexts = opened;
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: Parameters<typeof getContext>) {
      const context = getContext.apply(this, args);
      if (context && /webgl/.test(String(args[0]))) opened.push(`${String(args[0])} on #${this.id || '(no id)'}`);
      return context;
    } as typeof getContext;
  });
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  // every later call on the viewer's canvas returns that same context
  const opened = await page.evaluate(() => (window as unknown as { __contexts: string[] }).__contexts);
  expect(new Set(opened)).toEqual(new Set(['webgl2 on #viewport']));
});

// The Worker sends the vertex curvatures of the default mode before n_s, so the frames before
// ready() show the plain picture or the requested one, never the screen-space (shape-operator)
// stand-in between them, whose first draw cost SwiftShader 90-135 ms (issue 14).
test('the default scene draws only its plain and its requested variant before ready()', async ({ page }) => {
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  const frames = await page.evaluate(() =>
    performance
      .getEntriesByType('measure')
      .filter((entry) => entry.name.startsWith('shading: frame '))
      .map((entry) => entry.name.slice('shading: frame '.length)),
  );
  const variants = [...new Set(frames)];
  expect(variants.length, variants.join(', ')).toBeGreaterThan(0);
  for (const key of variants) {
    const plain = !key.includes('USE_SHARPENING'); // the plain counterpart: no enhancement at all
    const requested = key.includes('CURVATURE_METHOD_VERTEX') && key.includes('USE_SHARPENING') && key.includes('USE_REFLECTANCE_SCALING');
    expect(plain || requested, `a start-up frame in ${key}`).toBe(true);
  }
  expect(
    variants.some((key) => key.includes('CURVATURE_METHOD_VERTEX')),
    'the requested variant was drawn',
  ).toBe(true);
});

test('before ready(), the default scene fetches none of the code other scenes need: the two-level smoothing, the test surfaces, the bunny, the lessons', async ({
  page,
}) => {
  const fetched: string[] = [];
  page.on('request', (request) => fetched.push(new URL(request.url()).pathname));
  await page.goto('./');
  await page.waitForFunction(() => window.shading !== undefined);
  await page.evaluate(() => window.shading.ready());
  const before = [...fetched];
  expect(
    before.some((path) => /geometryWorker-.*\.js$/.test(path)),
    'the geometry Worker is among them',
  ).toBe(true);
  expect(before.filter((path) => /twoLevelGaussian|curvatureTestSurfaces|bunny|[Ll]esson/.test(path))).toEqual([]);
});
