/**
 * Numerical stability of the shader chunks, measured on the GPU: stability.html evaluates
 * the real chunks (shaders/chunks/ via the kernels in shaders/tests/) on grids of extreme
 * inputs into RGBA32F targets and the tests read the floats back (NaN and Inf included).
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { MODE_IDS, type ModeId } from '../../src/settings/modes.ts';
import { shaderVariant } from '../../src/render/shaderVariant.ts';
import type { KernelRequest } from '../../src/stability/gpuHarness.ts';
import type { StabilityResult } from '../../src/stability/main.ts';
import type { Settings } from '../../src/settings/Settings.ts';

type Vec3 = [number, number, number];

async function openHarness(page: Page): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('./stability.html');
  await page.waitForFunction(() => window.stability !== undefined, null, { timeout: 60_000 });
  expect(errors).toEqual([]);
}

async function evaluate(page: Page, request: KernelRequest): Promise<StabilityResult> {
  return page.evaluate((r) => window.stability.evaluate(r), request);
}

/** Sample i's output vec4. */
const out = (result: StabilityResult, i: number): [number, number, number, number] => [
  result.data[4 * i],
  result.data[4 * i + 1],
  result.data[4 * i + 2],
  result.data[4 * i + 3],
];

const FLOAT_MAX = 3.4028234663852886e38;
const f32 = (x: number) => Math.fround(x);
/** One unit in the last place of a float32 near x. */
const ulp = (x: number) => Math.max(2 ** -149, 2 ** (Math.floor(Math.log2(Math.max(Math.abs(x), 2 ** -126))) - 23));

function normalize(v: Vec3): Vec3 {
  const length = Math.hypot(...v);
  return [v[0] / length, v[1] / length, v[2] / length];
}

test.describe('G(delta, P) and P(k) on the GPU', () => {
  test.beforeEach(async ({ page }) => openHarness(page));

  test('G is finite and in [0, 1] for every delta and P; the naive Eq. 8 gives NaN at delta = 1 once exp(P) overflows', async ({
    page,
  }) => {
    const deltas = [0, 1e-30, 1e-7, 0.5, f32(1 - 1e-7), 1];
    const Ps = [0, 1e-30, 1e-7, 1, 80, 88, 89, 1e4, FLOAT_MAX, Infinity];
    const input: number[] = [];
    for (const d of deltas) for (const P of Ps) input.push(d, P, 0, 0);
    const result = await evaluate(page, { kernel: 'reflectanceScaling', inputs: [input] });
    const table: string[] = [];
    const naiveFailures: string[] = [];
    const uncappedFailures: string[] = [];
    let i = 0;
    for (const d of deltas) {
      const row: string[] = [];
      for (const P of Ps) {
        const [stable, naive, uncapped] = out(result, i++);
        row.push(`${stable.toPrecision(3)}|${naive.toPrecision(3)}`);
        expect(Number.isFinite(stable), `G(${d}, ${P}) = ${stable}`).toBe(true);
        expect(stable, `G(${d}, ${P})`).toBeGreaterThanOrEqual(0);
        expect(stable, `G(${d}, ${P})`).toBeLessThanOrEqual(1);
        expect(stable, `G(${d}, ${P}) <= delta`).toBeLessThanOrEqual(f32(d));
        if (P === 0) expect(stable, 'G(d, 0) = d exactly').toBe(f32(d));
        if (d === 0) expect(stable, 'G(0, P) = 0').toBe(0);
        if (d === 1) expect(stable, 'G(1, P) = 1').toBe(1);
        if (!Number.isFinite(naive)) naiveFailures.push(`d=${d} P=${P}: ${naive}`);
        if (!Number.isFinite(uncapped)) uncappedFailures.push(`d=${d} P=${P}: ${uncapped}`);
      }
      table.push(`delta ${String(d).padEnd(10)} ${row.join('  ')}`);
    }
    console.log(`stable|naive, P = ${Ps.join(', ')}\n${table.join('\n')}`);
    console.log('naive Eq. 8 not finite at:', naiveFailures.join('; '));
    console.log('reordered but uncapped not finite at:', uncappedFailures.join('; '));
    // The naive form fails exactly where exp(P) overflows float (P > 88.72) and 1 - delta = 0:
    // inf * 0 = NaN. Without the cap on P the reordered form fails at the same points.
    const expectedFailures = Ps.filter((P) => P > 88.72).map((P) => `d=1 P=${P}: NaN`);
    expect(naiveFailures).toEqual(expectedFailures);
    expect(uncappedFailures).toEqual(expectedFailures);
  });

  test('G matches logit G = logit delta - P away from the limits', async ({ page }) => {
    const cases: Array<[number, number]> = [];
    for (const d of [0.01, 0.2, 0.5, 0.8, 0.99]) for (const P of [0.01, 0.5, 1, 4, 10]) cases.push([d, P]);
    const result = await evaluate(page, { kernel: 'reflectanceScaling', inputs: [cases.flatMap(([d, P]) => [d, P, 0, 0])] });
    let worst = 0;
    cases.forEach(([d, P], i) => {
      const expected = d / (d + (1 - d) * Math.exp(P));
      const relative = Math.abs(out(result, i)[0] - expected) / expected;
      worst = Math.max(worst, relative);
    });
    console.log(`G against the closed form in float64: worst relative error ${worst.toExponential(2)}`);
    expect(worst).toBeLessThan(1e-5);
  });

  test('continuity: G -> delta as P -> 0+, G -> 1 as delta -> 1-, G -> 0 as delta -> 0+', async ({ page }) => {
    // P -> 0+: |G - delta| <= P delta (1 - delta) (the slope at P = 0) plus rounding.
    const deltas = [1e-7, 0.1, 0.5, 0.9, f32(1 - 1e-7)];
    const smallP = Array.from({ length: 12 }, (_, k) => 10 ** -(k + 1));
    const inputA: number[] = [];
    for (const d of deltas) for (const P of smallP) inputA.push(d, P, 0, 0);
    const a = await evaluate(page, { kernel: 'reflectanceScaling', inputs: [inputA] });
    let i = 0;
    let worstExcess = 0;
    for (const d of deltas) {
      for (const P of smallP) {
        const G = out(a, i++)[0];
        // dG/dP = -G (1 - G), which is d (1 - d) at P = 0 and within 1 + 2P of it for P <= 0.1
        const bound = P * d * (1 - d) * (1 + 2 * P) + 2 * ulp(d);
        worstExcess = Math.max(worstExcess, Math.abs(G - f32(d)) / bound);
        expect(Math.abs(G - f32(d)), `|G(${d}, ${P}) - d|`).toBeLessThanOrEqual(bound);
      }
    }
    console.log(`P -> 0+: |G - delta| / (P delta (1 - delta) + 2 ulp) at most ${worstExcess.toFixed(3)}`);

    // delta -> 1-: 1 - G <= e^P (1 - delta) (the slope at delta = 1) plus rounding, shrinking
    // monotonically to G(1, P) = 1.
    const Ps = [0.1, 1, 5, 10];
    const eps = Array.from({ length: 24 }, (_, k) => 2 ** -(k + 1));
    const inputB: number[] = [];
    for (const P of Ps) for (const e of eps) inputB.push(1 - e, P, 0, 0);
    for (const P of Ps) inputB.push(1, P, 0, 0);
    inputB.push(1 - 2 ** -24, 80, 0, 0, 1 - 2 ** -24, 16.6, 0, 0);
    const b = await evaluate(page, { kernel: 'reflectanceScaling', inputs: [inputB] });
    i = 0;
    for (const P of Ps) {
      let previousGap = Infinity;
      for (const e of eps) {
        const gap = 1 - out(b, i++)[0];
        expect(gap, `1 - G(1 - ${e}, ${P})`).toBeLessThanOrEqual(Math.exp(P) * e * 1.001 + 2 ** -23);
        expect(gap, `gap shrinks as delta -> 1 (P ${P}, eps ${e})`).toBeLessThanOrEqual(previousGap);
        previousGap = gap;
      }
      console.log(`delta -> 1-: P = ${P}: 1 - G(1 - 2^-24) = ${previousGap.toExponential(2)}`);
    }
    for (let k = 0; k < Ps.length; k++) expect(out(b, i++)[0]).toBe(1);
    const steep80 = out(b, i++)[0];
    const steep16 = out(b, i)[0];
    console.log(
      `steep limit: G(1 - 2^-24, 16.6) = ${steep16.toPrecision(3)}, G(1 - 2^-24, 80) = ${steep80.toExponential(2)} (G(1, P) = 1): for P > ~16.6 the rise to 1 is narrower than one float step of delta`,
    );

    // delta -> 0+: G / delta -> e^-P.
    const tinyDeltas = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10];
    const Pz = [1, 5, 10, 40];
    const inputC: number[] = [];
    for (const P of Pz) for (const d of tinyDeltas) inputC.push(d, P, 0, 0);
    const c = await evaluate(page, { kernel: 'reflectanceScaling', inputs: [inputC] });
    i = 0;
    for (const P of Pz) {
      let last = NaN;
      for (const d of tinyDeltas) {
        const G = out(c, i++)[0];
        expect(G).toBeGreaterThanOrEqual(0);
        expect(G).toBeLessThanOrEqual(d);
        last = G / f32(d);
      }
      const relative = Math.abs(last * Math.exp(P) - 1);
      console.log(`delta -> 0+: P = ${P}: G(1e-10)/1e-10 = ${last.toExponential(4)}, e^-P = ${Math.exp(-P).toExponential(4)}`);
      expect(relative).toBeLessThan(1e-4);
    }
  });

  test('P = (lambdaCurv |k|)^alpha -> 0 as lambdaCurv |k| -> 0+, and G(delta, P(k)) -> delta', async ({ page }) => {
    const ks = [0, ...Array.from({ length: 31 }, (_, j) => 10 ** -(30 - j))]; // 0, 1e-30 .. 1
    // alpha 1 and 2 also as the app draws them: variants without pow (shaderVariant.ts)
    const cases: [number, string[]][] = [
      [0.1, []],
      [0.5, []],
      [1, []],
      [1, ['CURVATURE_MAPPING_LINEAR']],
      [2, []],
      [2, ['CURVATURE_MAPPING_SQUARE']],
      [6, []],
    ];
    for (const [alpha, defines] of cases) {
      const result = await evaluate(page, {
        kernel: 'curvatureMapping',
        defines,
        inputs: [ks.flatMap((k) => [-k, 0.5, f32(1 - 1e-7), 0])], // negative: |k| is used
        uniforms: { lambdaCurv: 1, alpha },
      });
      let previous = -1;
      ks.forEach((k, i) => {
        const [P, G1] = out(result, i);
        const expected = Math.fround(k) ** alpha;
        expect(Number.isFinite(P), `P(${k}) alpha ${alpha}`).toBe(true);
        expect(P, `P monotone in |k| (alpha ${alpha}, k ${k})`).toBeGreaterThanOrEqual(previous);
        previous = P;
        if (expected > 1e-36) expect(Math.abs(P - expected) / expected, `P(${k}) alpha ${alpha}`).toBeLessThan(2e-5);
        else expect(P).toBeLessThanOrEqual(expected * 1.0001 + 1e-38); // float's denormal range
        expect(Math.abs(G1 - 0.5)).toBeLessThanOrEqual(0.25 * P + 1e-7);
        if (k === 0) {
          expect(P).toBe(0);
          expect(G1).toBe(0.5);
        }
      });
      console.log(
        `alpha ${alpha}${defines.length ? ` (${defines.join(' ')})` : ''}: P(1e-30) = ${out(result, 1)[0].toExponential(2)}, P(1e-7) = ${out(result, 24)[0].toExponential(2)}, P(1) = ${out(result, 31)[0]}`,
      );
    }
  });

  test('curvatureMapping and G stay finite for lambdaCurv, alpha and |k| at 0, tiny, huge, Inf and NaN', async ({ page }) => {
    const curvatures = [0, 1e-30, 1e-7, 1, 1e4, -1e4, 1e30, Infinity, NaN];
    const deltas = [0, 0.5, 1];
    const input: number[] = [];
    for (const k of curvatures) for (const d of deltas) input.push(k, d, f32(1 - 1e-7), 0);
    const summary: string[] = [];
    const problems: string[] = [];
    for (const lambdaCurv of [0, 1e-30, 0.08, 4, 1e30]) {
      for (const [alpha, defines] of [
        [0],
        [1e-30],
        [0.1],
        [1, 'CURVATURE_MAPPING_LINEAR'],
        [2],
        [2, 'CURVATURE_MAPPING_SQUARE'],
        [6],
        [100],
      ] as const) {
        const result = await evaluate(page, {
          kernel: 'curvatureMapping',
          defines: defines ? [defines] : [],
          inputs: [input],
          uniforms: { lambdaCurv, alpha },
        });
        const Ps: number[] = [];
        for (let i = 0; i < result.count; i++) {
          const [P, G1, G2] = out(result, i);
          const k = curvatures[Math.floor(i / deltas.length)];
          const d = deltas[i % deltas.length];
          const where = `lambdaCurv ${lambdaCurv} alpha ${alpha}${defines ? ` ${defines}` : ''} k ${k} delta ${d}`;
          if (Number.isNaN(P) || !(P >= 0)) problems.push(`P = ${P} at ${where}`);
          for (const G of [G1, G2]) if (!(Number.isFinite(G) && G >= 0 && G <= 1)) problems.push(`G = ${G} at ${where}`);
          // Inside the settings' ranges (lambdaCurv <= 4, alpha in [0.1, 6]) and the curvature
          // chunk's clamp (|k| <= 1e4), P itself is finite too.
          if (lambdaCurv <= 4 && alpha >= 0.1 && alpha <= 6 && Math.abs(k) <= 1e4 && !Number.isFinite(P))
            problems.push(`P = ${P} in range at ${where}`);
          if (d === 1 && G1 !== 1) problems.push(`G(1, P) = ${G1} at ${where}`);
          if (d === 0 && G1 !== 0) problems.push(`G(0, P) = ${G1} at ${where}`);
          Ps.push(P);
        }
        if (lambdaCurv === 4 || alpha === 0)
          summary.push(
            `lambdaCurv ${lambdaCurv} alpha ${alpha}: P over k = ${curvatures.map((k, j) => `${k}->${Ps[j * deltas.length].toPrecision(3)}`).join(' ')}`,
          );
      }
    }
    console.log(summary.join('\n'));
    expect(problems).toEqual([]);
  });
});

test.describe('normals, sharpening, light and view through the real style chunks', () => {
  test.beforeEach(async ({ page }) => openHarness(page));

  test('safeNormalize and safePow: zero, tiny, huge, Inf and NaN vectors give a unit vector', async ({ page }) => {
    const vectors: Vec3[] = [
      [0, 0, 0],
      [1e-20, 0, 0],
      [3e-20, -4e-20, 0],
      [1e-38, 1e-38, 0],
      [1e20, 1e20, 0],
      [3e38, 3e38, 3e38],
      [Infinity, 0, 0],
      [NaN, 0, 1],
      [0.6, 0.8, 0],
      [-0, -0, -0],
    ];
    const fallback: Vec3 = [0, 0, 1];
    // safePow's callers pass x in [0, 1] (they clamp n.h), where x^e is in [0, 1] for e >= 0.
    const pows: Array<[number, number]> = [
      [0, 0],
      [0, 1024],
      [1e-30, 0],
      [1, 1e30],
      [f32(1 - 1e-7), 1e30],
      [0.5, 0],
      [0.5, 1e30],
      [1e-30, 1e-30],
      [1, 0],
      [0.9, 1024],
    ];
    const result = await evaluate(page, {
      kernel: 'common',
      inputs: [vectors.flatMap((v) => [...v, 0]), vectors.flatMap(() => [...fallback, 0]), pows.flatMap(([x, e]) => [x, e, 0, 0])],
    });
    const lines: string[] = [];
    vectors.forEach((v, i) => {
      const [x, y, z, p] = out(result, i);
      const length = Math.hypot(x, y, z);
      lines.push(
        `safeNormalize(${v.join(', ')}) = (${[x, y, z].map((c) => c.toPrecision(4)).join(', ')}); safePow(${pows[i].join(', ')}) = ${p}`,
      );
      expect(Math.abs(length - 1), `|safeNormalize(${v})| = ${length}`).toBeLessThan(1e-6);
      expect(p >= 0 && p <= 1, `safePow(${pows[i]}) = ${p}`).toBe(true);
    });
    console.log(lines.join('\n'));
    // Tiny and huge vectors keep their direction; only undefined ones fall back.
    expect(
      out(result, 2)
        .slice(0, 3)
        .map((c) => Number(c.toFixed(5))),
    ).toEqual([0.6, -0.8, 0]);
    expect(
      out(result, 4)
        .slice(0, 3)
        .map((c) => Number(c.toFixed(5))),
    ).toEqual([0.70711, 0.70711, 0]);
    expect(out(result, 0).slice(0, 3)).toEqual(fallback);
  });

  test('sharpenNormal: lambda 0, negative, -1/2 with n_s = -n (the sum vanishes), huge; zero and flipped n_s', async ({ page }) => {
    const n = normalize([0.3, -0.2, 0.9]);
    const other = normalize([-0.5, 0.4, 0.6]);
    const cases: Array<{ name: string; n: Vec3; ns: Vec3; lambda: number; expect?: Vec3 }> = [
      { name: 'lambda 0', n, ns: other, lambda: 0, expect: n },
      { name: 'lambda -1 (smooths fully: n_s)', n, ns: other, lambda: -1, expect: other },
      { name: 'lambda -0.5, n_s = -n: sum vanishes', n, ns: [-n[0], -n[1], -n[2]], lambda: -0.5, expect: n },
      { name: 'lambda -1, n_s = 0: sum vanishes', n, ns: [0, 0, 0], lambda: -1, expect: n },
      { name: 'lambda 8', n, ns: other, lambda: 8 },
      {
        name: 'lambda 1e30: direction of n - n_s',
        n,
        ns: other,
        lambda: 1e30,
        expect: normalize([n[0] - other[0], n[1] - other[1], n[2] - other[2]]),
      },
      {
        name: 'lambda -1e30: direction of n_s - n',
        n,
        ns: other,
        lambda: -1e30,
        expect: normalize([other[0] - n[0], other[1] - n[1], other[2] - n[2]]),
      },
      { name: 'lambda 1e30, n_s = n', n, ns: n, lambda: 1e30, expect: n },
      { name: 'lambda 8, n_s = -n (flipped)', n, ns: [-n[0], -n[1], -n[2]], lambda: 8, expect: n },
      { name: 'lambda 2, n_s nearly -n', n, ns: normalize([-n[0] + 1e-4, -n[1], -n[2]]), lambda: -0.5 },
      { name: 'lambda Inf', n, ns: other, lambda: Infinity },
      { name: 'lambda NaN', n, ns: other, lambda: NaN },
    ];
    const result = await evaluate(page, {
      kernel: 'sharpening',
      inputs: [cases.flatMap((c) => [...c.n, 0]), cases.flatMap((c) => [...c.ns, 0]), cases.flatMap((c) => [c.lambda, 0, 0, 0])],
    });
    const lines: string[] = [];
    cases.forEach((c, i) => {
      const [x, y, z, length] = out(result, i);
      lines.push(`${c.name}: n' = (${[x, y, z].map((v) => v.toFixed(5)).join(', ')}), |n'| = ${length}`);
      expect([x, y, z].every(Number.isFinite), `${c.name}: finite`).toBe(true);
      expect(Math.abs(Math.hypot(x, y, z) - 1), `${c.name}: unit`).toBeLessThan(1e-5);
      if (c.expect) expect(x * c.expect[0] + y * c.expect[1] + z * c.expect[2], `${c.name}: direction`).toBeGreaterThan(0.99999);
    });
    console.log(lines.join('\n'));
  });

  /** The style defines of a mode, from the app's own variant builder (curvature is an input here). */
  function styleDefines(mode: ModeId): string[] {
    return Object.keys(shaderVariant({ mode, curvatureMethod: 'shape-operator', reflectanceScaling: 'all-styles' }).defines).filter(
      (name) => name !== 'USE_CURVATURE' && !name.startsWith('MEASURE_') && name !== 'CURVATURE_METHOD_SEED',
    );
  }

  /** The largest value a mode's unclamped colour can take (its term weights times the colours). */
  function colourBound(mode: ModeId, u: Record<string, unknown>): number {
    const max = (name: string) => Math.max(...(u[name] as number[]));
    const ka = u.ka as number,
      kd = u.kd as number,
      ks = u.ks as number;
    if (mode === 'lambert') return ka * max('ambientColor') + kd * max('diffuseColor');
    // the scaling function is at most exp(c) for |c| <= 0.5 (tanh times max(w - 0.5, 0))
    if (mode === 'radiance-scaling') return ka * max('ambientColor') + kd * max('diffuseColor') * Math.exp(0.5);
    if (mode.endsWith('blinn-phong')) return ka * max('ambientColor') + kd * max('diffuseColor') + ks * max('specularColor');
    // Blinn-Phong times c + 1, c at most 2 * 0.25 / (0.5 / ridge^2) = ridge^2
    if (mode === 'screen-space-cavity')
      return (ka * max('ambientColor') + kd * max('diffuseColor') + ks * max('specularColor')) * (1 + (u.cavityRidge as number) ** 2);
    // exaggerated shading: the shade c in [0, 1] times L_d
    if (mode === 'exaggerated-shading') return max('diffuseColor');
    if (mode.endsWith('toon')) return Math.max(max('toonColor1'), max('toonColor2'), max('toonColor3'), max('toonColor4'));
    if (mode.endsWith('gooch')) {
      const tones = [0, 1, 2].flatMap((c) => [
        (u.goochWarm as number[])[c] + (u.goochB as number) * (u.goochSurface as number[])[c],
        (u.goochCool as number[])[c] + (u.goochA as number) * (u.goochSurface as number[])[c],
      ]);
      return Math.max(...tones) + ks * max('specularColor');
    }
    // the painted sphere: its brighter colour plus the highlight's weight
    if (mode === 'matcap') return Math.max(max('matcapCentre'), max('matcapRim')) + (u.matcapHighlight as number);
    return 1; // normal view 0.5 n + 0.5 and the colour map
  }

  test('every mode: zero, flipped, tiny normals; light behind, along the view and opposite it; shininess 0 and huge; extreme lambdas', async ({
    page,
  }) => {
    test.setTimeout(300_000);
    const n = normalize([0.2, 0.3, 0.93]);
    const view: Vec3 = [0, 0, -3]; // the eye looks along -z; the view direction is +z
    const nearZ = (s: number): Vec3 => normalize([s * 1e-4, -s * 0.7e-4, 1]);
    const normals: Vec3[] = [n, [0, 0, 0], [-n[0], -n[1], -n[2]], [1e-20, 0, 1e-20], [1e20, 1e20, 0], [0, 0, 1], nearZ(1), nearZ(3)];
    const smoothNormals: Vec3[] = [n, [-n[0], -n[1], -n[2]], [0, 0, 0], normalize([0.5, -0.5, 0.7])];
    const lights: Vec3[] = [
      [0, 0, 1], // along the view (towards the eye): l = v
      [0, 0, -1], // exactly opposite the view: l + v = 0, no halfway vector
      [-n[0], -n[1], -n[2]], // exactly behind the surface
      normalize([0.4, 0.5, 0.77]),
      nearZ(2),
    ];
    const curvatures = [0, 1e-7, 1, -1, 1e4, -1e4];
    const inputs: number[][] = [[], [], [], []];
    for (const vn of normals)
      for (const facing of [1, -1])
        for (const ns of smoothNormals)
          for (const k of curvatures)
            for (const l of lights) {
              inputs[0].push(...vn, facing);
              inputs[1].push(...ns, k);
              inputs[2].push(...view, 0);
              inputs[3].push(...l, 0);
            }
    // Light, view and normal all along one direction a: n.h is 1 up to rounding, and rounds
    // above 1 for some a, where (n.h)^shininess overflows for a huge exponent.
    let seed = 12345;
    const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) * 2 - 1;
    for (let j = 0; j < 512; j++) {
      const a = normalize([random() * 0.5, random() * 0.5, 1]);
      inputs[0].push(...a, 1);
      inputs[1].push(...a, 0);
      inputs[2].push(-3 * a[0], -3 * a[1], -3 * a[2], 0);
      inputs[3].push(...a, 0);
    }
    const settingsCases: Array<Partial<Settings>> = [
      {},
      { shininess: 0 },
      { shininess: 1024 },
      { shininess: 1e30 },
      { lambdaSharp: -1, lambdaCurv: 4, alpha: 6 },
      { lambdaSharp: -0.5 },
      { lambdaSharp: 8, lambdaCurv: 4, alpha: 0.1 },
      { lambdaSharp: 1e30, lambdaCurv: 1e30, alpha: 100 },
      { lambdaCurv: 4, alpha: 0 },
      { lambdaCurv: 1e-30, alpha: 1e-30 },
      { ka: 1, kd: 1, ks: 1, shininess: 0, lambdaCurv: 0 },
    ];
    const report: string[] = [];
    for (const mode of MODE_IDS) {
      const defines = styleDefines(mode);
      let samples = 0,
        nan = 0,
        inf = 0,
        negative = 0,
        aboveBound = 0,
        aboveOne = 0,
        maxValue = 0,
        nanP = 0;
      for (const patch of settingsCases) {
        const uniforms = await page.evaluate((p) => window.stability.uniformsFor(p), patch);
        // shininess, lambdas and alpha beyond the settings' ranges go straight to the uniforms
        Object.assign(uniforms, patch);
        const bound = colourBound(mode, uniforms);
        const result = await evaluate(page, { kernel: 'fragment', inputs, defines, uniforms });
        for (let i = 0; i < result.count; i++) {
          for (let c = 0; c < 3; c++) {
            const v = result.data[4 * i + c];
            samples++;
            if (Number.isNaN(v)) nan++;
            else if (!Number.isFinite(v)) inf++;
            else {
              if (v < 0) negative++;
              if (v > bound * (1 + 1e-6)) aboveBound++;
              if (v > 1) aboveOne++;
              maxValue = Math.max(maxValue, v);
            }
          }
          if (Number.isNaN(result.data[4 * i + 3])) nanP++;
        }
      }
      report.push(
        `${mode.padEnd(22)} ${samples} channels: NaN ${nan}, Inf ${inf}, < 0 ${negative}, > bound ${aboveBound}, > 1 ${aboveOne}, max ${maxValue.toFixed(4)}`,
      );
      expect({ mode, nan, inf, negative, aboveBound, nanP }).toEqual({ mode, nan: 0, inf: 0, negative: 0, aboveBound: 0, nanP: 0 });
    }
    console.log(report.join('\n'));
  });
});

test.describe('screen-space curvature (shaders/chunks/curvature.glsl) on chosen 2x2 quads', () => {
  test.beforeEach(async ({ page }) => openHarness(page));

  /** A 2x2 pixel quad on a sphere of radius R (centre on the view axis at depth -D), centred on the surface point of unit normal m, with pixel step h. */
  function sphereQuad(R: number, D: number, m: Vec3, h: number): { positions: number[]; normals: number[] } {
    const positions: number[] = [];
    const normals: number[] = [];
    // tangent directions of the surface at m, in the screen's x and y
    for (const [dx, dy] of [
      [0, 0],
      [1, 0],
      [0, 1],
      [1, 1],
    ]) {
      const x = R * m[0] + dx * h,
        y = R * m[1] + dy * h;
      const zz = R * R - x * x - y * y;
      const z = Math.sqrt(Math.max(zz, 0));
      const normal = normalize([x, y, z]);
      positions.push(x, y, z - D, 0);
      normals.push(...normal, 0);
    }
    return { positions, normals };
  }

  test('finite and clamped for curvature 0, tiny, huge, at silhouettes, edge-on and on NaN input; 1/R where resolvable', async ({
    page,
  }) => {
    const cases: Array<{ name: string; quad: { positions: number[]; normals: number[] }; expected?: number; tolerance?: number }> = [];
    // Resolvable: the pixel step h is 1e-3 R and the depth 3 max(R, 1) (positions are in model
    // radii, so a small feature can be close to the eye but the model centre is >= 1.05 away).
    for (const R of [1e-3, 0.1, 1, 10, 1e3, 1e6])
      cases.push({
        name: `sphere R ${R}`,
        quad: sphereQuad(R, 3 * Math.max(R, 1), normalize([0.1, 0.2, 1]), R * 1e-3),
        expected: 1 / R,
        tolerance: 0.01,
      });
    cases.push({
      name: 'sphere R 1e-5: H = 1e5, clamped to 1e4',
      quad: sphereQuad(1e-5, 3e-5, [0, 0, 1], 1e-8),
      expected: 1e4,
      tolerance: 0,
    });
    // Unresolvable: steps of a few float ulps of the depth. Only finiteness and the clamp hold.
    cases.push({ name: 'sphere R 1e-3 at depth 3, h 1e-6 (4 ulps of depth)', quad: sphereQuad(1e-3, 3, [0, 0, 1], 1e-6) });
    cases.push({ name: 'sphere R 1e-6 at depth 3, h 1e-9 (below one ulp)', quad: sphereQuad(1e-6, 3, [0, 0, 1], 1e-9) });
    cases.push({ name: 'sphere silhouette (n.v = 0.01)', quad: sphereQuad(1, 3, normalize([0.99995, 0, 0.01]), -1e-6) });
    cases.push({ name: 'sphere silhouette (n.v = 0)', quad: sphereQuad(1, 3, [1, 0, 0], -1e-4) });
    const flat = {
      positions: [0, 0, -3, 0, 1e-3, 0, -3, 0, 0, 1e-3, -3, 0, 1e-3, 1e-3, -3, 0],
      normals: Array(4).fill([0, 0, 1, 0]).flat(),
    };
    cases.push({ name: 'plane', quad: flat, expected: 0, tolerance: 0 });
    const edgeOn = {
      positions: [0, 0, -3, 0, 1e-3, 0, -3, 0, 0, 0, -3, 0, 1e-3, 0, -3, 0],
      normals: [0, 1, 0, 0, 0.1, 0.99, 0, 0, 0, 1, 0, 0, 0.1, 0.99, 0, 0],
    };
    cases.push({ name: 'edge-on footprint (dp/dy = 0)', quad: edgeOn, expected: 0, tolerance: 0 });
    const collinear = {
      positions: [0, 0, -3, 0, 1e-3, 1e-3, -3, 0, 2e-3, 2e-3, -3, 0, 3e-3, 3e-3, -3, 0],
      normals: [0, 0, 1, 0, 0.1, 0, 0.995, 0, 0.2, 0, 0.98, 0, 0.3, 0, 0.954, 0],
    };
    cases.push({ name: 'collinear footprint (dp/dx || dp/dy)', quad: collinear, expected: 0, tolerance: 0 });
    const normalJump = { positions: flat.positions, normals: [0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0] };
    cases.push({ name: 'normal jumps across the quad (crease)', quad: normalJump });
    const tinyFootprint = {
      positions: [0, 0, -1, 0, 1e-30, 0, -1, 0, 0, 1e-30, -1, 0, 1e-30, 1e-30, -1, 0],
      normals: [0, 0, 1, 0, 0.1, 0, 0.995, 0, 0, 0.1, 0.995, 0, 0.1, 0.1, 0.99, 0],
    };
    cases.push({ name: 'footprint 1e-30 (underflow)', quad: tinyFootprint });
    const hugeFootprint = {
      positions: [0, 0, -1, 0, 1e20, 0, -1, 0, 0, 1e20, -1, 0, 1e20, 1e20, -1, 0],
      normals: [0, 0, 1, 0, 0.1, 0, 0.995, 0, 0, 0.1, 0.995, 0, 0.1, 0.1, 0.99, 0],
    };
    cases.push({ name: 'footprint 1e20 (overflow)', quad: hugeFootprint });
    const nanQuad = { positions: [NaN, 0, -1, 0, 1e-3, 0, -1, 0, 0, 1e-3, -1, 0, 1e-3, 1e-3, -1, 0], normals: flat.normals };
    cases.push({ name: 'NaN position', quad: nanQuad });
    const infQuad = { positions: [0, 0, -1, 0, Infinity, 0, -1, 0, 0, 1e-3, -1, 0, 1e-3, 1e-3, -1, 0], normals: flat.normals };
    cases.push({ name: 'Inf position', quad: infQuad });

    const lines: string[] = [];
    for (const method of ['shape-operator', 'seed'] as const) {
      const result = await evaluate(page, {
        kernel: 'curvature',
        width: 2,
        inputs: [
          cases.flatMap((c) => c.quad.positions),
          cases.flatMap((c) => c.quad.normals),
          cases.flatMap(() => [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]),
        ],
        defines: method === 'seed' ? ['CURVATURE_METHOD_SEED'] : [],
        uniforms: { lambdaCurv: 4, alpha: 6 },
      });
      cases.forEach((c, q) => {
        // all four pixels of the quad
        for (let p = 0; p < 4; p++) {
          const [H, P, G] = out(result, 4 * q + p);
          expect(Number.isFinite(H), `${method} ${c.name}: H = ${H}`).toBe(true);
          expect(Math.abs(H), `${method} ${c.name}: clamp`).toBeLessThanOrEqual(method === 'seed' ? 1 : 1e4);
          expect(Number.isNaN(P), `${method} ${c.name}: P`).toBe(false);
          expect(Number.isFinite(G) && G >= 0 && G <= 0.5, `${method} ${c.name}: G(0.5, P) = ${G}`).toBe(true);
        }
        const [H] = out(result, 4 * q);
        lines.push(`${method} ${c.name}: H = ${H.toPrecision(5)}${c.expected !== undefined ? ` (expected ${c.expected})` : ''}`);
        if (method === 'shape-operator' && c.expected !== undefined) {
          expect(Math.abs(H - c.expected), `${c.name}: H = ${H}`).toBeLessThanOrEqual(c.tolerance! * Math.max(c.expected, 1e-3));
        }
      });
    }
    console.log(lines.join('\n'));
  });
});
