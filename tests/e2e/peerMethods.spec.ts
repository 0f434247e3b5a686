/**
 * The peer methods (issue 13): radiance scaling (Vergne et al. 2010, as MeshLab ships it) and
 * Blender's screen-space cavity, as pixel facts against their base shading, read back as floats.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { afterRestDelay, openApp, canvasHalves, largestDifference } from './support/appPage.ts';
import { chooseFile, writeObj, type MeshData } from './support/badInputCorpus.ts';
import { TORUS_MAJOR, TORUS_MINOR } from '../../src/models/curvatureTestSurfaces.ts';
import type { Settings } from '../../src/settings/Settings.ts';

/** Which pixels a statistic takes, by the surface point they show (object space). */
type Region =
  | { kind: 'all' }
  | { kind: 'sphere-front' }
  | { kind: 'disc'; radius: number }
  /** torus pixels with cos(v) above / below a bound whose base luminance is over `lit` */
  | { kind: 'torus-ring'; cosAbove?: number; cosBelow?: number; lit: number };

/** Keeps the unclamped colour and the surface point of every pixel in `patch`'s state, as `name`. */
async function picture(page: Page, name: string, patch: Partial<Settings>): Promise<void> {
  await page.evaluate(
    async ([name, patch]) => {
      await window.shading.set(patch);
      const color = (await window.shading.measure('color')).data;
      const position = (await window.shading.measure('position')).data;
      const w = window as unknown as { pictures?: Record<string, { color: Float32Array; position: Float32Array }> };
      (w.pictures ??= {})[name] = { color, position };
    },
    [name, patch] as const,
  );
}

/** Over the pixels both pictures cover in `region`: the largest colour difference and the median luminance ratio. */
async function compare(page: Page, method: string, base: string, region: Region) {
  return page.evaluate(
    ([method, base, region, torusMajor]) => {
      const w = window as unknown as { pictures: Record<string, { color: Float32Array; position: Float32Array }> };
      const [m, b] = [w.pictures[method], w.pictures[base]];
      const luminance = (c: Float32Array, i: number) => 0.2126 * c[4 * i] + 0.7152 * c[4 * i + 1] + 0.0722 * c[4 * i + 2];
      const ratios: number[] = [];
      let largest = 0;
      for (let i = 0; i < b.color.length / 4; i++) {
        if (b.position[4 * i + 3] !== 1 || m.position[4 * i + 3] !== 1) continue;
        const [x, y, z] = [b.position[4 * i], b.position[4 * i + 1], b.position[4 * i + 2]];
        if (region.kind === 'sphere-front' && !(z / Math.hypot(x, y, z) > 0.9)) continue;
        if (region.kind === 'disc' && !(Math.hypot(x, y) < region.radius)) continue;
        if (region.kind === 'torus-ring') {
          const radial = Math.hypot(x, y) - torusMajor;
          const cosV = radial / Math.hypot(radial, z);
          if (region.cosAbove !== undefined && !(cosV > region.cosAbove)) continue;
          if (region.cosBelow !== undefined && !(cosV < region.cosBelow)) continue;
          if (!(luminance(b.color, i) > region.lit)) continue;
        }
        for (let k = 0; k < 3; k++) largest = Math.max(largest, Math.abs(m.color[4 * i + k] - b.color[4 * i + k]));
        ratios.push(luminance(m.color, i) / luminance(b.color, i));
      }
      ratios.sort((p, q) => p - q);
      return { pixels: ratios.length, largest, medianRatio: ratios[Math.floor(ratios.length / 2)] ?? NaN };
    },
    [method, base, region, TORUS_MAJOR] as const,
  );
}

/** A grid over [-1, 1]^2 with height z(x, y), as an indexed mesh. */
function heightField(cells: number, height: (x: number, y: number) => number): MeshData {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let j = 0; j <= cells; j++)
    for (let i = 0; i <= cells; i++) {
      const [x, y] = [(2 * i) / cells - 1, (2 * j) / cells - 1];
      positions.push(x, y, height(x, y));
    }
  const at = (i: number, j: number) => j * (cells + 1) + i;
  for (let j = 0; j < cells; j++)
    for (let i = 0; i < cells; i++) indices.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
  return { positions, indices };
}

test('at zero strength each peer method is its base shading: radiance scaling is Lambert, the cavity is Blinn-Phong', async ({ page }) => {
  const log = await openApp(page, 'model=bunny&mode=lambert');
  await picture(page, 'lambert', { mode: 'lambert' });
  await picture(page, 'radiance off', { mode: 'radiance-scaling', radianceEnhancement: 0 });
  await picture(page, 'radiance', { mode: 'radiance-scaling', radianceEnhancement: 0.5 });
  await picture(page, 'blinn-phong', { mode: 'blinn-phong' });
  await picture(page, 'cavity off', { mode: 'screen-space-cavity', cavityRidge: 0, cavityValley: 0 });
  await picture(page, 'cavity', { mode: 'screen-space-cavity', cavityRidge: 1, cavityValley: 1 });
  const all = { kind: 'all' } as const;
  const radianceOff = await compare(page, 'radiance off', 'lambert', all);
  const cavityOff = await compare(page, 'cavity off', 'blinn-phong', all);
  console.log(
    `zero strength: radiance scaling vs Lambert ${JSON.stringify(radianceOff)}, cavity vs Blinn-Phong ${JSON.stringify(cavityOff)}`,
  );
  expect(radianceOff.pixels).toBeGreaterThan(20_000);
  expect(radianceOff.largest).toBeLessThanOrEqual(1 / 255);
  expect(cavityOff.pixels).toBeGreaterThan(20_000);
  expect(cavityOff.largest).toBeLessThanOrEqual(1 / 255);
  // and at their defaults they do change the picture
  expect((await compare(page, 'radiance', 'lambert', all)).largest).toBeGreaterThan(0.05);
  expect((await compare(page, 'cavity', 'blinn-phong', all)).largest).toBeGreaterThan(0.05);
  expect(log.errors).toEqual([]);
});

test('radiance scaling brightens the convex outer ring of a torus and darkens its concave inner ring; invert swaps them', async ({
  page,
}) => {
  // Its curvature is that of the picture (the divergence of the projected gradient), not
  // of the surface: seen at 20-35 degrees elevation the inner wall's pixels read slightly
  // convex (median ratio 1.02 and 1.0004, measured), at 50-65 degrees concave, as it is.
  const log = await openApp(page, 'model=torus&mode=lambert&cameraElevation=50');
  await picture(page, 'lambert', { mode: 'lambert' });
  await picture(page, 'radiance', { mode: 'radiance-scaling', radianceEnhancement: 1, radianceInvert: false });
  await picture(page, 'inverted', { mode: 'radiance-scaling', radianceEnhancement: 1, radianceInvert: true });
  // lit pixels only: below an intensity of a = 0.1 the scaling function turns the other way
  const outer = { kind: 'torus-ring', cosAbove: 0.9, lit: 0.25 } as const;
  const inner = { kind: 'torus-ring', cosBelow: -0.95, lit: 0.25 } as const;
  const result = {
    outer: await compare(page, 'radiance', 'lambert', outer),
    inner: await compare(page, 'radiance', 'lambert', inner),
    outerInverted: await compare(page, 'inverted', 'lambert', outer),
    innerInverted: await compare(page, 'inverted', 'lambert', inner),
  };
  console.log(`torus (R ${TORUS_MAJOR}, r ${TORUS_MINOR}), radiance scaling / Lambert: ${JSON.stringify(result)}`);
  expect(result.outer.pixels).toBeGreaterThan(500);
  expect(result.inner.pixels).toBeGreaterThan(100);
  expect(result.outer.medianRatio).toBeGreaterThan(1.015);
  expect(result.inner.medianRatio).toBeLessThan(0.996);
  expect(result.outerInverted.medianRatio).toBeLessThan(0.985);
  expect(result.innerInverted.medianRatio).toBeGreaterThan(1.004);
  expect(log.errors).toEqual([]);
});

test("radiance scaling's lit spheres: an even blend at transition 0 and enhancement 0, the warm sphere where convex, the cool one where inverted, and the enhancement brightens convex", async ({
  page,
}) => {
  const log = await openApp(page, 'model=sphere&mode=normal');
  const sideLight = { lightFollowsCamera: true, lightAzimuth: 90, lightElevation: 0 } as const; // l = view +x
  const spheres = { mode: 'radiance-scaling', radianceLitSpheres: true, ...sideLight } as const;
  await picture(page, 'normal', { mode: 'normal', ...sideLight });
  await picture(page, 'even', { ...spheres, radianceEnhancement: 0, radianceTransition: 0 });
  await picture(page, 'blended', { ...spheres, radianceEnhancement: 0, radianceTransition: 1 });
  await picture(page, 'inverted', { ...spheres, radianceEnhancement: 0, radianceTransition: 1, radianceInvert: true });
  await picture(page, 'enhanced', { ...spheres, radianceEnhancement: 1, radianceTransition: 0, radianceInvert: false });
  const { shininess } = await page.evaluate(() => window.shading.get());
  const facts = await page.evaluate(
    ([shininess]) => {
      const w = window as unknown as { pictures: Record<string, { color: Float32Array; position: Float32Array }> };
      const p = w.pictures;
      // the shader's lit sphere (chunks/radianceScalingVergne.glsl) for l = +x, v = +z
      const halfway = [Math.SQRT1_2, 0, Math.SQRT1_2];
      const litSphere = (n: number[], base: number[]) => {
        const diffuse = Math.max(n[0], 0);
        const highlight = n[0] <= 0 ? 0 : Math.min(Math.max(n[0] * halfway[0] + n[2] * halfway[2], 0), 1) ** shininess;
        return base.map((b) => b * (0.2 + 0.6 * diffuse) + 0.2 * highlight);
      };
      const luminance = (c: Float32Array, i: number) => 0.2126 * c[4 * i] + 0.7152 * c[4 * i + 1] + 0.0722 * c[4 * i + 2];
      let [pixels, largestEven, front, warmer, cooler, brightened] = [0, 0, 0, 0, 0, 0];
      for (let i = 0; i < p.normal.color.length / 4; i++) {
        if (p.normal.position[4 * i + 3] !== 1) continue;
        const n = [0, 1, 2].map((k) => 2 * p.normal.color[4 * i + k] - 1);
        const convex = litSphere(n, [0.95, 0.72, 0.42]);
        const concave = litSphere(n, [0.36, 0.5, 0.85]);
        pixels++;
        for (let k = 0; k < 3; k++) largestEven = Math.max(largestEven, Math.abs(p.even.color[4 * i + k] - 0.5 * (convex[k] + concave[k])));
        // the front of the sphere, clear of the silhouette's weighting
        const [x, y, z] = [0, 1, 2].map((k) => p.normal.position[4 * i + k]);
        if (!(z / Math.hypot(x, y, z) > 0.8)) continue;
        front++;
        const distance = (picture: Float32Array, to: number[]) => Math.hypot(...[0, 1, 2].map((k) => picture[4 * i + k] - to[k]));
        if (distance(p.blended.color, convex) < distance(p.blended.color, concave)) warmer++;
        if (distance(p.inverted.color, concave) < distance(p.inverted.color, convex)) cooler++;
        if (luminance(p.enhanced.color, i) > luminance(p.even.color, i)) brightened++;
      }
      return { pixels, largestEven, front, warmer, cooler, brightened };
    },
    [shininess] as const,
  );
  console.log(`lit spheres on a sphere: ${JSON.stringify(facts)}`);
  expect(facts.pixels).toBeGreaterThan(20_000);
  expect(facts.largestEven).toBeLessThanOrEqual(1 / 255);
  expect(facts.front).toBeGreaterThan(10_000);
  expect(facts.warmer / facts.front).toBeGreaterThan(0.9);
  expect(facts.cooler / facts.front).toBeGreaterThan(0.9);
  expect(facts.brightened / facts.front).toBeGreaterThan(0.9);
  expect(log.errors).toEqual([]);
});

test('the cavity factor is exactly 1 on a plane, above 1 on a convex sphere and below 1 inside a concave bowl', async ({ page }) => {
  const log = await openApp(page, 'model=sphere&mode=blinn-phong');
  const both = async (name: string) => {
    await picture(page, `${name} blinn-phong`, { mode: 'blinn-phong' });
    await picture(page, `${name} cavity`, { mode: 'screen-space-cavity', cavityRidge: 1, cavityValley: 1 });
  };
  await both('sphere');
  const sphere = await compare(page, 'sphere cavity', 'sphere blinn-phong', { kind: 'sphere-front' });

  await chooseFile(page, { name: 'plane.obj', bytes: new TextEncoder().encode(writeObj(heightField(40, () => 0))) });
  await both('plane');
  const plane = await compare(page, 'plane cavity', 'plane blinn-phong', { kind: 'all' });

  // the inside of a spherical cap of radius 1.5 seen from above: concave towards the viewer
  const bowlHeight = (x: number, y: number) => 1.5 - Math.sqrt(1.5 * 1.5 - x * x - y * y);
  await chooseFile(page, { name: 'bowl.obj', bytes: new TextEncoder().encode(writeObj(heightField(60, bowlHeight))) });
  await both('bowl');
  const bowl = await compare(page, 'bowl cavity', 'bowl blinn-phong', { kind: 'disc', radius: 0.6 });

  console.log(
    `cavity / Blinn-Phong: sphere front ${JSON.stringify(sphere)}, plane ${JSON.stringify(plane)}, bowl centre ${JSON.stringify(bowl)}`,
  );
  expect(sphere.pixels).toBeGreaterThan(5000);
  expect(sphere.medianRatio).toBeGreaterThan(1);
  expect(plane.pixels).toBeGreaterThan(20_000);
  expect(plane.largest).toBe(0);
  expect(bowl.pixels).toBeGreaterThan(2000);
  expect(bowl.medianRatio).toBeLessThan(1);
  expect(log.errors).toEqual([]);
});

test('the peer methods keep their pre-pass only while shown, and have no still frame (their features are pixel-sized)', async ({
  page,
}) => {
  const log = await openApp(page, 'model=bunny&mode=radiance-scaling');
  expect((await page.evaluate(() => window.shading.resources())).depthGradientPass).toBe(true);
  await page.evaluate(() => window.shading.set({ mode: 'lambert' }));
  expect((await page.evaluate(() => window.shading.resources())).depthGradientPass).toBe(false);
  await page.evaluate(() => window.shading.set({ mode: 'screen-space-cavity' }));
  expect((await page.evaluate(() => window.shading.resources())).depthGradientPass).toBe(true);
  expect(await page.evaluate(() => window.shading.resources().attributes)).toEqual(['normal', 'position']);
  // no still frame: none has come once the scheduler has had its chance...
  await page.evaluate(() => window.shading.ready());
  const drawn = await page.evaluate(() => window.shading.frames());
  await afterRestDelay(page);
  expect(await page.evaluate(() => window.shading.frames())).toEqual({ ...drawn, still: 0, showingStill: false });
  // ...where in Lambert the same wait brings one
  await page.evaluate(() => window.shading.set({ mode: 'lambert' }));
  await page.evaluate(() => window.shading.ready());
  await afterRestDelay(page);
  expect(await page.evaluate(() => window.shading.frames())).toMatchObject({ still: drawn.still + 1, showingStill: true });
  expect(log.errors).toEqual([]);
});

test('?preset=compare-methods opens the paper side by side with radiance scaling on the bunny, each side drawn as it is alone', async ({
  page,
}) => {
  const log = await openApp(page, 'preset=compare-methods');
  const settings = await page.evaluate(() => window.shading.get());
  expect([settings.model, settings.mode, settings.compare, settings.compareLeftMode]).toEqual([
    'bunny',
    'enhanced-blinn-phong',
    'side-by-side',
    'radiance-scaling',
  ]);
  // the left half is radiance scaling: the same as when both sides show it
  const preset = await canvasHalves(page);
  await page.evaluate(() => window.shading.set({ mode: 'radiance-scaling' }));
  const bothRadiance = await canvasHalves(page);
  // the right half is the paper's whatever the left shows (a peer method on a side: no still frame in either state)
  await page.evaluate(() => window.shading.set({ mode: 'enhanced-blinn-phong', compareLeftMode: 'screen-space-cavity' }));
  const cavityLeft = await canvasHalves(page);
  expect(largestDifference(preset.left, bothRadiance.left)).toBeLessThanOrEqual(1);
  expect(largestDifference(preset.right, cavityLeft.right)).toBeLessThanOrEqual(1);
  expect(largestDifference(preset.right, bothRadiance.right)).toBeGreaterThan(20); // the two methods differ
  expect(largestDifference(preset.left, cavityLeft.left)).toBeGreaterThan(20);
  expect(log.errors).toEqual([]);
});

test("the pixel probe shows a peer method's own c and factor, beside the paper's values", async ({ page }) => {
  const log = await openApp(page, 'model=sphere&mode=screen-space-cavity');
  const cavity = (await page.evaluate(() => window.shading.probe(400, 300)))!;
  expect(cavity.covered).toBe(true);
  expect(cavity.peerCurvature).toBeGreaterThan(0); // the sphere is convex
  expect(cavity.peerFactor).toBeCloseTo(1 + cavity.peerCurvature, 6);
  await expect(page.locator('.pixel-probe')).toContainText('c, cavity curvature');

  await page.evaluate(() => window.shading.set({ mode: 'radiance-scaling' }));
  const radiance = (await page.evaluate(() => window.shading.probe(400, 300)))!;
  expect(radiance.peerCurvature).toBeGreaterThan(0);
  // lit (rho_d above a = 0.1) and convex: the scaling function brightens
  expect(radiance.deltaOfNormal).toBeGreaterThan(0.1);
  expect(radiance.peerFactor).toBeGreaterThan(1);
  await expect(page.locator('.pixel-probe')).toContainText('radiance-scaling curvature');

  await page.evaluate(() => window.shading.set({ mode: 'blinn-phong' }));
  const paper = (await page.evaluate(() => window.shading.probe(400, 300)))!;
  expect([paper.peerCurvature, paper.peerFactor]).toEqual([0, 1]);
  expect(log.errors).toEqual([]);
});
