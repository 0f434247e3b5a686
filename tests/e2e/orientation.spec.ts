/**
 * Orientation: the up-axis setting turns a model stored Z-up (as scans and CAD parts often
 * are) so that it stands on screen, and "frame" views it from a 3/4 angle. The test model is
 * a pedestal made here: a wide slab at z in [0, 0.3] under a tall column up to z = 2.3.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { openApp, expectCleanConsole } from './support/appPage.ts';
import { dropFile, writeObj, type MeshData } from './support/badInputCorpus.ts';

/** An axis-aligned box as 8 corners and 12 outward triangles, appended to `mesh`. */
function addBox(mesh: { positions: number[]; indices: number[] }, [x0, y0, z0]: number[], [x1, y1, z1]: number[]): void {
  const base = mesh.positions.length / 3;
  for (const z of [z0, z1]) for (const y of [y0, y1]) for (const x of [x0, x1]) mesh.positions.push(x, y, z);
  // corner i: x = bit 0, y = bit 1, z = bit 2
  const quads = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
  ];
  for (const [a, b, c, d] of quads) mesh.indices.push(base + a, base + b, base + c, base + a, base + c, base + d);
}

function pedestal(): MeshData {
  const mesh = { positions: [] as number[], indices: [] as number[] };
  addBox(mesh, [-0.5, -0.5, 0], [0.5, 0.5, 0.3]);
  addBox(mesh, [-0.2, -0.2, 0.3], [0.2, 0.2, 2.3]);
  return mesh;
}
const PEDESTAL = { name: 'pedestal-z-up.obj', bytes: new TextEncoder().encode(writeObj(pedestal())) };

interface Silhouette {
  /** Bounding box height / width of the covered pixels. */
  aspect: number;
  /** Mean covered width of the top and bottom few rows, in pixels. */
  topWidth: number;
  bottomWidth: number;
  /** Mean covered width of a few rows at that fraction of the outline's height from its top. */
  widthAt: Record<'9%' | '40%' | '60%' | '91%', number>;
  middleWidth: number;
}

/** The model's outline in a float read-back of the view (alpha marks the surface). */
async function silhouette(page: Page): Promise<Silhouette> {
  return page.evaluate(async () => {
    const image = await window.shading.measure('color');
    const widths: number[] = []; // from the top row down
    for (let row = image.height - 1; row >= 0; row--) {
      let covered = 0;
      for (let x = 0; x < image.width; x++) if (image.data[4 * (row * image.width + x) + 3] > 0.5) covered++;
      widths.push(covered);
    }
    let left = image.width,
      right = -1;
    for (let row = 0; row < image.height; row++) {
      for (let x = 0; x < image.width; x++) {
        if (image.data[4 * (row * image.width + x) + 3] > 0.5) {
          left = Math.min(left, x);
          right = Math.max(right, x);
        }
      }
    }
    const rows = widths
      .map((w, i) => [w, i])
      .filter(([w]) => w > 0)
      .map(([, i]) => i);
    const [top, bottom] = [rows[0], rows[rows.length - 1]];
    const height = bottom - top + 1;
    const band = Math.max(2, Math.round(height * 0.015));
    const mean = (from: number) => widths.slice(from, from + band).reduce((a, b) => a + b, 0) / band;
    const at = (fraction: number) => mean(top + Math.round(height * fraction));
    return {
      aspect: height / (right - left + 1),
      topWidth: mean(top),
      bottomWidth: mean(bottom - band + 1),
      middleWidth: at(0.4),
      widthAt: { '9%': at(0.09), '40%': at(0.4), '60%': at(0.6), '91%': at(0.91) },
    };
  });
}

test('a Z-up model with upAxis z stands tall, its base down; +Y (the default) shows it from the top', async ({ page }) => {
  const log = await openApp(page, 'mode=lambert');
  await dropFile(page, PEDESTAL);
  expect(await page.evaluate(() => window.shading.get().upAxis)).toBe('y');
  const fromTop = await silhouette(page);
  // looking down the column at the square slab
  expect(fromTop.aspect).toBeGreaterThan(0.8);
  expect(fromTop.aspect).toBeLessThan(1.25);

  const upAxis = page.locator('.lil-controller').filter({ has: page.locator('.lil-name', { hasText: /^up axis$/ }) });
  await upAxis.locator('select').selectOption({ label: '+Z' });
  await page.evaluate(() => window.shading.ready());
  expect(await page.evaluate(() => window.shading.get().upAxis)).toBe('z');
  const standing = await silhouette(page);
  expect(standing.aspect, 'tall: 2.3 high, 1 wide').toBeGreaterThan(1.8);
  expect(standing.widthAt['91%'], 'the slab is at the bottom').toBeGreaterThan(2 * standing.widthAt['40%']);
  // the permalink carries it
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).get('upAxis'))).toBe('z');

  await page.evaluate(() => window.shading.set({ upAxis: '-z' }));
  const upsideDown = await silhouette(page);
  expect(upsideDown.aspect).toBeGreaterThan(1.8);
  expect(upsideDown.widthAt['9%'], 'the slab is at the top').toBeGreaterThan(2 * upsideDown.widthAt['60%']);
  await expect(upAxis.locator('.lil-display')).toHaveText('−Z');

  // the mesh data are not changed: the same model, only turned
  const info = await page.evaluate(() => window.shading.modelInfo());
  expect(info).toMatchObject({ triangleCount: 24 });
  expectCleanConsole(log);
});

test("a loaded file keeps the permalink's state: up axis and camera from the URL stay", async ({ page }) => {
  const log = await openApp(page, 'mode=lambert&upAxis=z&cameraAzimuth=20&cameraElevation=10');
  await dropFile(page, PEDESTAL);
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ upAxis: 'z', cameraAzimuth: 20, cameraElevation: 10 });
  await expect.poll(() => page.evaluate(() => location.search)).toMatch(/upAxis=z.*cameraAzimuth=20.*cameraElevation=10/);
  const standing = await silhouette(page);
  expect(standing.aspect).toBeGreaterThan(1.8);
  expect(standing.widthAt['91%'], 'the slab is at the bottom').toBeGreaterThan(2 * standing.widthAt['40%']);
  expectCleanConsole(log);
});

test("frame (button, key F, API) views the model from a 3/4 angle: the column's top face comes into view", async ({ page }) => {
  const log = await openApp(page, 'mode=lambert&upAxis=z');
  await dropFile(page, PEDESTAL);
  const front = await silhouette(page);
  // seen level from the front, the column ends in a flat edge as wide as the column
  expect(front.topWidth / front.middleWidth).toBeGreaterThan(0.85);

  await page.getByRole('button', { name: 'frame (F)' }).click();
  await page.evaluate(() => window.shading.ready());
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ cameraAzimuth: 35, cameraElevation: 25, cameraDistance: 3.6 });
  const framed = await silhouette(page);
  // from above at an angle the top face is a rhombus: the outline narrows to its far corner
  expect(framed.topWidth / framed.middleWidth).toBeLessThan(0.6);
  expect(framed.aspect).toBeGreaterThan(1.5); // still standing

  await page.evaluate(() => window.shading.set({ cameraAzimuth: 0, cameraElevation: 0, cameraDistance: 8 }));
  // lil-gui keeps key presses inside the panel to itself: the shortcut is for the page
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('f');
  await expect.poll(() => page.evaluate(() => window.shading.get().cameraElevation)).toBe(25);
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ cameraAzimuth: 35, cameraDistance: 3.6 });

  await page.evaluate(() => window.shading.set({ cameraAzimuth: -60, cameraElevation: -10 }));
  await page.evaluate(() => window.shading.frame());
  expect(await page.evaluate(() => window.shading.get())).toMatchObject({ cameraAzimuth: 35, cameraElevation: 25 });
  const again = await silhouette(page);
  expect(again.topWidth / again.middleWidth).toBeCloseTo(framed.topWidth / framed.middleWidth, 2);
  expectCleanConsole(log);
});

test('upAxis is refused with a warning when it is not an axis, and the model stays as it was', async ({ page }) => {
  const log = await openApp(page, 'upAxis=w');
  expect(await page.evaluate(() => window.shading.get().upAxis)).toBe('y');
  expect(log.warnings.some((w) => w.includes('upAxis') && w.includes('"w"'))).toBe(true);
});
