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
