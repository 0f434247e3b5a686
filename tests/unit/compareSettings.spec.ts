/** The comparison's settings in Node: the left side's own values, their URL form and the probe's readout. */
import { test, expect } from '@playwright/test';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { applyPatch, validatePatch } from '../../src/settings/validateSettings.ts';
import { queryFromSettings, settingsFromQuery } from '../../src/settings/urlState.ts';
import { sideSettings, leftMode } from '../../src/settings/compareSides.ts';
import { probeLines } from '../../src/ui/probeText.ts';
import type { ProbeReading } from '../../src/app/probeReading.ts';
import type { Settings } from '../../src/settings/Settings.ts';

function collectWarnings(): { warn: (message: string) => void; warnings: string[] } {
  const warnings: string[] = [];
  return { warn: (message) => warnings.push(message), warnings };
}

test("the left side lays its own values over the right side's, with its own mode", () => {
  const settings = applyPatch({ ...DEFAULT_SETTINGS }, {
    mode: 'enhanced-toon',
    sigma: 3,
    left: { lambdaSharp: 0, toonBands: 5 },
  } as Partial<Settings>);
  expect(leftMode(settings)).toBe('toon');
  const left = sideSettings(settings, 'left');
  expect(left.mode).toBe('toon');
  expect(left.lambdaSharp).toBe(0);
  expect(left.sigma).toBe(3); // not overridden: follows the right side
  expect(sideSettings(settings, 'right')).toBe(settings);
  // a patch replaces the left values as a whole; one without `left` keeps them
  expect(applyPatch(settings, { alpha: 3 }).left).toEqual({ lambdaSharp: 0, toonBands: 5 });
  expect(applyPatch(settings, { left: { alpha: 1 } }).left).toEqual({ alpha: 1 });
});

test("the left side's values are validated like any setting, and shared ones are refused", () => {
  const { warn, warnings } = collectWarnings();
  const patch = validatePatch({ left: { sigma: -5, lambdaSharp: 'x', cameraAzimuth: 10, mode: 'toon', alpha: 3 } }, warn);
  expect(patch.left).toEqual({ sigma: 0, alpha: 3 });
  for (const key of ['left.sigma', 'left.lambdaSharp', 'left.cameraAzimuth', 'left.mode']) {
    expect(
      warnings.some((w) => w.includes(`"${key}"`)),
      key,
    ).toBe(true);
  }
  expect(validatePatch({ left: [1, 2] }, warn).left).toBeUndefined();
  expect(validatePatch({ left: null }, warn).left).toBeUndefined();
});

test('left.<key> round-trips through the query string', () => {
  const settings = applyPatch({ ...DEFAULT_SETTINGS }, {
    compare: 'split',
    left: { sigma: 5, goochWarm: '#804000', linkLambdas: true },
  } as Partial<Settings>);
  const query = queryFromSettings(settings, DEFAULT_SETTINGS);
  expect(query).toContain('left.sigma=5');
  const { warn, warnings } = collectWarnings();
  const restored = settingsFromQuery(`?${query}`, DEFAULT_SETTINGS, warn);
  expect(warnings).toEqual([]);
  expect(restored).toEqual(settings);
});

const READING: ProbeReading = {
  side: null,
  mode: 'enhanced-blinn-phong',
  covered: true,
  normal: [0, 0, 1],
  smoothedNormal: [0, 0.1, 0.995],
  sharpenedNormal: [0, -0.2, 0.98],
  curvatureOfNormal: 1,
  curvatureOfSharpened: 1.5,
  deltaOfNormal: 0.7,
  deltaOfSharpened: 0.6,
  curvatureMapping: 0.0144,
  reflectanceScale: 0.59,
  peerCurvature: 0,
  peerFactor: 1,
};

test('the probe readout names each quantity with the live parameters of the probed side', () => {
  const settings = applyPatch({ ...DEFAULT_SETTINGS }, { compare: 'split', left: { sigma: 5, lambdaSharp: 0.5 } } as Partial<Settings>);
  const right = probeLines(READING, settings);
  expect(right.find((l) => l.label.startsWith('n′ ='))!.label).toBe('n′ = normalize(n + 2 (n − n_s))');
  // the default detail floor: the buffer holds n − (n_σ0 − n_s)
  expect(right[2].label).toBe(`n − (n_σ0 − n_s) (σ = ${DEFAULT_SETTINGS.sigma} %, σ0 = ${DEFAULT_SETTINGS.detailSigma} %)`);
  expect(right.find((l) => l.label.startsWith('G('))!.value).toBe('0.59');
  expect(right.find((l) => l.label === 'this mode uses')!.value).toBe('n′ and G');

  const left = probeLines({ ...READING, side: 'left', mode: 'blinn-phong' }, settings);
  expect(left.find((l) => l.label === 'mode')!.value).toBe('Blinn-Phong (left side)');
  expect(left[2].label).toBe(`n − (n_σ0 − n_s) (σ = 5 %, σ0 = ${DEFAULT_SETTINGS.detailSigma} %)`);
  // without a floor it is n_s itself; a floor above sigma is taken as sigma (an empty band)
  const unfloored = applyPatch({ ...DEFAULT_SETTINGS }, { compare: 'split', left: { sigma: 1, detailSigma: 0 } } as Partial<Settings>);
  expect(probeLines({ ...READING, side: 'left' }, unfloored)[2].label).toBe('n_s (σ = 1 % of radius)');
  const above = applyPatch({ ...DEFAULT_SETTINGS }, { compare: 'split', left: { sigma: 1 } } as Partial<Settings>);
  expect(probeLines({ ...READING, side: 'left' }, above)[2].label).toBe('n − (n_σ0 − n_s) (σ = 1 %, σ0 = 1 %)');
  expect(left.find((l) => l.label.startsWith('n′ ='))!.label).toBe('n′ = normalize(n + 0.5 (n − n_s))');
  expect(left.find((l) => l.label === 'this mode uses')!.value).toMatch(/^n and δ\(n\)/);
});

test('the probe readout: background, the hessian method, tiny and non-finite values', () => {
  expect(probeLines({ ...READING, covered: false }, { ...DEFAULT_SETTINGS })).toEqual([
    { label: 'Enhanced Blinn-Phong', value: 'background: no surface here' },
  ]);
  const hessian = probeLines(READING, { ...DEFAULT_SETTINGS, curvatureMethod: 'hessian' });
  expect(hessian.find((l) => l.label.startsWith('k(n),'))!.value).toMatch(/^n\/a/);
  const odd = probeLines({ ...READING, curvatureMapping: 2.5e-7, reflectanceScale: Number.NaN }, { ...DEFAULT_SETTINGS });
  expect(odd.find((l) => l.label.startsWith('P ='))!.value).toBe('2.50e-7');
  expect(odd.find((l) => l.label.startsWith('G('))!.value).toBe('NaN');
  const seed = probeLines(READING, { ...DEFAULT_SETTINGS, linkLambdas: true, lambdaSharp: 1.1, lambdaCurv: 1.1 });
  expect(seed.find((l) => l.label.startsWith('P ='))!.label).toBe('P = (1.1 |k(n′)|)^2');
});
