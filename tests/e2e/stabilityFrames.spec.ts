/**
 * Full frames on the GPU: every mode of the real app rendered into an RGBA32F target
 * (window.shading.measure('color'): unclamped colour, alpha 1 on the model) under extreme
 * settings, and meshes with faults through the real viewer, counting NaN, Inf and
 * out-of-range pixels. An 8-bit canvas would hide NaN (it shows as black or clamps).
 *
 * "In range" for the unclamped colour: finite, >= 0 and <= the mode's largest possible
 * value (its term weights times the largest colour channel; > 1 is legitimate when
 * ka + kd + ks > 1 and is clipped by the display's clamp to [0, 1]).
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { MODE_IDS, type ModeId } from '../../src/settings/modes.ts';
import type { Settings } from '../../src/settings/Settings.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { frameStats, type FrameStats } from '../../src/stability/frameStats.ts';
import { openApp, expectCleanConsole } from './support/appPage.ts';

// Every set() draws the canvas, and at rest its 2x2 still frame, before the 200 x 150 read-back:
// a canvas of the read-back's size makes the grid 2.2x faster and measures the same pixels.
test.use({ viewport: { width: 200, height: 150 } });

const hexMax = (hex: string) => Math.max(...[1, 3, 5].map((i) => Number.parseInt(hex.slice(i, i + 2), 16) / 255));
const hexChannel = (hex: string, c: number) => Number.parseInt(hex.slice(1 + 2 * c, 3 + 2 * c), 16) / 255;

// the scaling function sigma(rho, c) of chunks/radianceScalingVergne.glsl, a = 0.1
const radianceWarp = (rho: number, c: number) => {
  const e = Math.exp(-c);
  return (0.1 * e + rho * (1 - 0.1 - 0.1 * e)) / (0.1 + rho * (e - 0.1 - 0.1 * e));
};

function colourBound(mode: ModeId, s: Settings): number {
  if (mode === 'lambert') return s.ka * hexMax(s.ambientColor) + s.kd * hexMax(s.diffuseColor);
  // the scaling function is at most exp(|c|), |c| <= 0.5 (tanh times max(w - 0.5, 0))
  // lit spheres: each channel of the blend S is at most 1, and sigma(|S|, c) grows with |S| <= sqrt 3 and c <= 0.5
  if (mode === 'radiance-scaling' && s.radianceLitSpheres) return radianceWarp(Math.sqrt(3), 0.5);
  if (mode === 'radiance-scaling') return s.ka * hexMax(s.ambientColor) + s.kd * hexMax(s.diffuseColor) * Math.exp(0.5);
  const blinnPhong = s.ka * hexMax(s.ambientColor) + s.kd * hexMax(s.diffuseColor) + s.ks * hexMax(s.specularColor);
  if (mode.endsWith('blinn-phong')) return blinnPhong;
  // times c + 1, c at most 2 * 0.25 / (0.5 / ridge^2) = ridge^2
  if (mode === 'screen-space-cavity') return blinnPhong * (1 + s.cavityRidge ** 2);
  // the shade c = 0.5 + 0.5 sum k_i clamp(..) is in [0, 1] (the k_i sum to 1), times L_d
  if (mode === 'exaggerated-shading') return hexMax(s.diffuseColor);
  if (mode.endsWith('toon')) return Math.max(...[s.toonColor1, s.toonColor2, s.toonColor3, s.toonColor4].map(hexMax));
  if (mode.endsWith('gooch')) {
    const tones = [0, 1, 2].flatMap((c) => [
      hexChannel(s.goochWarm, c) + s.goochB * hexChannel(s.goochSurface, c),
      hexChannel(s.goochCool, c) + s.goochA * hexChannel(s.goochSurface, c),
    ]);
    return Math.max(...tones) + s.ks * hexMax(s.specularColor);
  }
  return 1; // normal view and colour map
}

const EXTREMES: Array<[string, Partial<Settings>]> = [
  ['defaults', {}],
  ['lambdaSharp -1', { lambdaSharp: -1 }],
  ['lambdaSharp 8', { lambdaSharp: 8 }],
  ['lambdaCurv 0', { lambdaCurv: 0 }],
  ['lambdaCurv 4, alpha 6', { lambdaCurv: 4, alpha: 6 }],
  ['lambdaCurv 4, alpha 0.1', { lambdaCurv: 4, alpha: 0.1 }],
  ['shininess 0', { shininess: 0 }],
  ['shininess 1024', { shininess: 1024 }],
  ['light along the view', { lightFollowsCamera: true, lightAzimuth: 0, lightElevation: 0 }],
  ['light behind', { lightFollowsCamera: true, lightAzimuth: 180, lightElevation: 0 }],
  ['modelScale 1e-6', { modelScale: 1e-6 }],
  ['modelScale 1e6', { modelScale: 1e6 }],
  ['cameraDistance 1.05', { cameraDistance: 1.05 }],
  ['cameraDistance 100', { cameraDistance: 100 }],
  ['cameraElevation 89 (grazing)', { cameraElevation: 89 }],
  ['hessian estimator, lambdaCurv 4', { curvatureMethod: 'hessian', lambdaCurv: 4 }],
  ['hessian f = 1, grazing', { curvatureMethod: 'hessian', hessianForeshortening: 1, cameraElevation: 89, lambdaCurv: 4 }],
  ['vertex estimator, lambdaCurv 4', { curvatureMethod: 'vertex', lambdaCurv: 4 }],
  ['seed estimator, lambdaCurv 4', { curvatureMethod: 'seed', lambdaCurv: 4 }],
  [
    'peer methods at their strongest',
    {
      radianceEnhancement: 1,
      radianceInvert: true,
      radianceLitSpheres: true,
      radianceTransition: 1,
      cavityRidge: 2,
      cavityValley: 2,
      exaggeratedScales: 8,
      exaggeratedSigma0: 0.25,
      exaggeration: 1000,
      exaggeratedContribution: -2,
    },
  ],
  [
    // the same scales as above (smoothed once: 2 (2^7 0.25)^2 = 2048 diffusion steps), coarse ones favoured
    'exaggerated shading: coarse scales favoured',
    { exaggeratedScales: 8, exaggeratedSigma0: 0.25, exaggeratedContribution: 1, exaggeration: 1000 },
  ],
  [
    'all at once',
    {
      lambdaSharp: 8,
      lambdaCurv: 4,
      alpha: 6,
      shininess: 1024,
      ka: 1,
      kd: 1,
      ks: 1,
      modelScale: 1e6,
      cameraDistance: 1.05,
      lightAzimuth: 180,
      lightElevation: 0,
      radianceEnhancement: 1,
      cavityRidge: 2,
      cavityValley: 2,
      exaggeratedScales: 8,
      exaggeratedSigma0: 0.25,
      exaggeration: 1000,
    },
  ],
];

const SIZE: [number, number] = [200, 150];

// STABILITY_MODES=a,b runs those modes' rows alone (a mode just added, on a loaded machine)
const ONLY = process.env.STABILITY_MODES?.split(',');
const GRID_MODES = ONLY ? MODE_IDS.filter((mode) => ONLY.includes(mode)) : MODE_IDS;

async function measureStats(page: Page): Promise<FrameStats> {
  // The floats come back to Node (NaN and Inf survive Playwright's serialiser) and are
  // counted by the same code the stability page uses.
  const data = await page.evaluate(async (size) => Array.from((await window.shading.measure('color', size[0], size[1])).data), SIZE);
  return frameStats(data);
}

for (const model of ['bumpy', 'torus'] as const) {
  test(`every mode on the ${model} under extreme settings: no NaN, no Inf, colour in range`, async ({ page }) => {
    test.setTimeout(900_000); // 14 modes x 23 settings, on a shared 2-core machine
    const log = await openApp(page, `model=${model}`);
    const lines: string[] = [];
    const problems: string[] = [];
    for (const [name, patch] of EXTREMES) {
      for (const mode of GRID_MODES) {
        await page.evaluate((p) => window.shading.set(p), { ...DEFAULT_SETTINGS, model, ...patch, mode });
        const settings = await page.evaluate(() => window.shading.get());
        const stats = await measureStats(page);
        const bound = colourBound(mode, settings);
        const where = `${model} ${name} ${mode}`;
        if (stats.nan || stats.inf || stats.negative || stats.dirtyBackground) problems.push(`${where}: ${JSON.stringify(stats)}`);
        if (stats.max > bound * (1 + 1e-5)) problems.push(`${where}: max ${stats.max} above the bound ${bound}`);
        // at cameraDistance 100 the model covers ~10 of the 200 x 150 read-back's pixels
        if (stats.modelPixels < 5) problems.push(`${where}: only ${stats.modelPixels} model pixels`);
        lines.push(
          `${where.padEnd(58)} model px ${String(stats.modelPixels).padStart(5)}  NaN ${stats.nan} Inf ${stats.inf} <0 ${stats.negative}  max ${stats.max.toFixed(3)} (bound ${bound.toFixed(3)})  >1 px ${stats.aboveOne}`,
        );
      }
    }
    console.log(lines.join('\n'));
    expect(problems).toEqual([]);
    expectCleanConsole(log);
  });
}

test.describe('meshes with faults through the real viewer (stability.html)', () => {
  /** A latitude-longitude sphere patch as a triangle list, for building faulty meshes. */
  function grid(n: number, radius = 1, offset: [number, number, number] = [0, 0, 0]): { positions: number[]; indices: number[] } {
    const positions: number[] = [];
    const indices: number[] = [];
    for (let i = 0; i <= n; i++) {
      const theta = (Math.PI * i) / n;
      for (let j = 0; j <= n; j++) {
        const phi = (2 * Math.PI * j) / n;
        positions.push(
          offset[0] + radius * Math.sin(theta) * Math.cos(phi),
          offset[1] + radius * Math.cos(theta),
          offset[2] + radius * Math.sin(theta) * Math.sin(phi),
        );
      }
    }
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        const a = i * (n + 1) + j,
          b = a + 1,
          c = a + n + 1,
          d = c + 1;
        indices.push(a, b, d, a, d, c);
      }
    }
    return { positions, indices };
  }

  const faults: Array<[string, () => { positions: number[]; indices: number[] }]> = [
    ['clean', () => grid(24)],
    [
      'degenerate triangles (collinear and repeated corners)',
      () => {
        const m = grid(24);
        m.indices.push(0, 0, 1, 5, 6, 6);
        const p0 = m.positions.length / 3;
        m.positions.push(2, 0, 0, 2.5, 0, 0, 3, 0, 0); // collinear: zero area
        m.indices.push(p0, p0 + 1, p0 + 2);
        return m;
      },
    ],
    [
      'every triangle duplicated',
      () => {
        const m = grid(24);
        m.indices.push(...m.indices);
        return m;
      },
    ],
    [
      'duplicated with opposite winding',
      () => {
        const m = grid(24);
        const flipped: number[] = [];
        for (let t = 0; t < m.indices.length; t += 3) flipped.push(m.indices[t], m.indices[t + 2], m.indices[t + 1]);
        m.indices.push(...flipped);
        return m;
      },
    ],
    [
      'inconsistent winding (every other triangle flipped)',
      () => {
        const m = grid(24);
        for (let t = 0; t < m.indices.length; t += 6) [m.indices[t + 1], m.indices[t + 2]] = [m.indices[t + 2], m.indices[t + 1]];
        return m;
      },
    ],
    [
      'isolated vertices',
      () => {
        const m = grid(24);
        m.positions.push(5, 5, 5, -5, 0, 0);
        return m;
      },
    ],
    [
      'non-manifold edge (three fins on one edge)',
      () => {
        const m = grid(24);
        const p0 = m.positions.length / 3;
        m.positions.push(0, 0, 1.5, 0, 1, 1.5, 1, 0.5, 1.5, -1, 0.5, 1.5, 0, 0.5, 2.5);
        m.indices.push(p0, p0 + 1, p0 + 2, p0, p0 + 1, p0 + 3, p0, p0 + 1, p0 + 4);
        return m;
      },
    ],
    ['a single triangle', () => ({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] })],
    ['1e-6 across', () => grid(24, 5e-7)],
    ['1e6 across', () => grid(24, 5e5)],
    ['offset by 1e5 (1 across)', () => grid(24, 0.5, [1e5, -1e5, 1e5])],
  ];

  test('each loads and renders every mode with no NaN, no Inf and no negative colour', async ({ page }) => {
    test.setTimeout(600_000);
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto('./stability.html');
    await page.waitForFunction(() => window.stability !== undefined, null, { timeout: 60_000 });
    const lines: string[] = [];
    const problems: string[] = [];
    for (const [name, build] of faults) {
      const mesh = build();
      const info = await page.evaluate(([p, i]) => window.stability.viewer.load(p, i), [mesh.positions, mesh.indices] as const);
      const totals = { modelPixels: 0, nan: 0, inf: 0, negative: 0, dirty: 0, max: 0 };
      for (const mode of MODE_IDS) {
        await page.evaluate((m) => window.stability.viewer.set({ mode: m, lambdaSharp: 8, lambdaCurv: 4, alpha: 2 }), mode);
        const stats = await page.evaluate(() => window.stability.viewer.measureColor(200, 150));
        totals.modelPixels += stats.modelPixels;
        totals.nan += stats.nan;
        totals.inf += stats.inf;
        totals.negative += stats.negative;
        totals.dirty += stats.dirtyBackground;
        totals.max = Math.max(totals.max, stats.max);
        if (stats.modelPixels === 0) problems.push(`${name} ${mode}: nothing drawn`);
      }
      if (totals.nan || totals.inf || totals.negative || totals.dirty) problems.push(`${name}: ${JSON.stringify(totals)}`);
      lines.push(
        `${name.padEnd(52)} ${info!.vertexCount} vertices, ${info!.triangleCount} triangles; over 11 modes: model px ${totals.modelPixels}, NaN ${totals.nan}, Inf ${totals.inf}, <0 ${totals.negative}, max ${totals.max.toFixed(3)}`,
      );
    }
    console.log(lines.join('\n'));
    expect(problems).toEqual([]);
    expect(errors).toEqual([]);
  });
});

test('without highp floats in fragment shaders the app shows a clear message and does not start', async ({ page }) => {
  for (const precision of [10, 0]) {
    await page.addInitScript((bits) => {
      const original = WebGL2RenderingContext.prototype.getShaderPrecisionFormat;
      WebGL2RenderingContext.prototype.getShaderPrecisionFormat = function (shaderType: number, precisionType: number) {
        const format = original.call(this, shaderType, precisionType);
        if (shaderType !== this.FRAGMENT_SHADER || precisionType !== this.HIGH_FLOAT) return format;
        // what a mediump-only GPU reports: highp falls back to mediump's 10 bits, or 0 if absent
        return { precision: bits, rangeMin: bits ? 15 : 0, rangeMax: bits ? 15 : 0 } as WebGLShaderPrecisionFormat;
      };
    }, precision);
    await page.goto('./');
    await expect(page.getByRole('alert')).toContainText(/high-precision \(highp\) floats/);
    expect(await page.evaluate(() => window.shading === undefined)).toBe(true);
  }
});
