import { test, expect } from './support/test.ts';
import { MODE_IDS } from '../../src/settings/modes.ts';
import { openApp, snapshotPixels, compareImages, expectCleanConsole, type Pixels } from './support/appPage.ts';

for (const model of ['sphere', 'bumpy'] as const) {
  test(`all modes render on the ${model} without console errors, and differ from each other`, async ({ page }) => {
    const log = await openApp(page, `model=${model}`);
    const pictures = new Map<string, Pixels>();
    for (const mode of MODE_IDS) {
      await page.evaluate((m) => window.shading.set({ mode: m }), mode);
      expect(await page.evaluate(() => window.shading.get().mode)).toBe(mode);
      pictures.set(mode, await snapshotPixels(page));
    }
    expectCleanConsole(log);

    // On a sphere n - n_s is ~0 and the curvature is 1 everywhere, so P = (0.08 * 1)^2 is
    // tiny: every enhanced mode looks like its plain one there, and must.
    const enhancementPairs = [
      'blinn-phong|enhanced-blinn-phong',
      'toon|enhanced-toon',
      'gooch|enhanced-gooch',
      'normal|enhanced-normal',
      'curvature|enhanced-curvature',
    ];
    // The peer methods' screen-space curvature is that of the picture: over a smooth sphere a
    // few pixels wide per degree it is small, so they look like their base shading there too.
    const peerPairs = ['lambert|radiance-scaling', 'blinn-phong|screen-space-cavity', 'enhanced-blinn-phong|screen-space-cavity'];
    const expectedAlike = new Set(model === 'sphere' ? [...enhancementPairs, ...peerPairs] : []);
    for (let i = 0; i < MODE_IDS.length; i++) {
      for (let j = i + 1; j < MODE_IDS.length; j++) {
        const pair = `${MODE_IDS[i]}|${MODE_IDS[j]}`;
        const { differingFraction } = compareImages(pictures.get(MODE_IDS[i])!, pictures.get(MODE_IDS[j])!, 8);
        if (expectedAlike.has(pair)) expect(differingFraction, pair).toBeLessThan(0.01);
        else expect(differingFraction, `${pair} should differ`).toBeGreaterThan(0.02);
      }
    }
  });
}

test('MatCap: the sphere facing the camera takes the centre colour, its silhouette the rim colour, and the light does not act', async ({
  page,
}) => {
  const log = await openApp(page, 'model=sphere');
  const centre = [32, 192, 64];
  const rim = [192, 32, 32];
  // falloff 8: t = n.z^8 is ~0 where n turns away (n.z <= 0.3 at a perspective silhouette), 1 facing the camera
  await page.evaluate(() =>
    window.shading.set({ mode: 'matcap', matcapCentre: '#20c040', matcapRim: '#c02020', matcapFalloff: 8, matcapHighlight: 0 }),
  );
  const pixels = await snapshotPixels(page);
  const at = (x: number, y: number) => [...pixels.data.subarray(4 * (y * pixels.width + x), 4 * (y * pixels.width + x) + 3)];
  const [cx, cy] = [Math.floor(pixels.width / 2), Math.floor(pixels.height / 2)];
  const near = (value: number[], expected: number[], tolerance: number) => value.every((c, i) => Math.abs(c - expected[i]) <= tolerance);
  expect(near(at(cx, cy), centre, 1), `centre pixel ${at(cx, cy)}`).toBe(true);
  // walk left from the centre to the background; two pixels inside the silhouette is the rim
  const background = at(0, cy);
  let edge = cx;
  while (edge > 0 && !near(at(edge, cy), background, 2)) edge--;
  expect(edge, 'the sphere ends inside the canvas').toBeGreaterThan(0);
  expect(near(at(edge + 3, cy), rim, 3), `silhouette pixel ${at(edge + 3, cy)}`).toBe(true);

  // view-locked: turning the light changes nothing; the highlight brightens up and to the left of the centre
  const before = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ lightAzimuth: -120, lightElevation: -30, lightFollowsCamera: false }));
  expect(compareImages(before, await snapshotPixels(page), 0).differingFraction).toBe(0);
  const upLeft = [cx - Math.round((cx - edge) * 0.3), cy - Math.round((cx - edge) * 0.37)];
  const plain = at(upLeft[0], upLeft[1]);
  await page.evaluate(() => window.shading.set({ matcapHighlight: 1 }));
  const lit = await snapshotPixels(page);
  const litAt = [...lit.data.subarray(4 * (upLeft[1] * lit.width + upLeft[0]), 4 * (upLeft[1] * lit.width + upLeft[0]) + 3)];
  expect(
    litAt.every((c, i) => c >= plain[i] + 40 || c === 255),
    `highlight ${plain} -> ${litAt}`,
  ).toBe(true);
  expectCleanConsole(log);
});
