/** The scale section's verdicts (issue 24): PASS and FAIL where measurable, n/a with the reason where not. */

import { test, expect } from '@playwright/test';
import { SCALE_SWEEPS, type ScaleResult, type ScaleRow } from '../../src/report/scaleSweep.ts';
import { scaleMarkdown, scaleTargets, targetVerdict } from '../../src/report/scaleDocument.ts';

const row = (
  tessellation: number,
  e: number,
  sigmaEdgeLengths: number,
  d: number | null = null,
  dPlain: number | null = null,
): ScaleRow => ({
  model: 'wave',
  tessellation,
  mesh: { triangles: tessellation, radius: 1, meanEdgeLength: 0.01, sigmaEdgeLengths },
  e,
  d,
  dPlain,
});

function result(rows: ScaleRow[], surfaces = ['wave']): ScaleResult {
  return {
    config: { ...SCALE_SWEEPS.full, surfaces: surfaces as ScaleResult['config']['surfaces'], scan: null, noise: [] },
    sigma: 2.7,
    detailSigma: 0,
    rows,
    twoResolutions: [],
    noise: [],
    skipped: [],
    targets: [],
    seconds: 0,
  };
}

test('the band: inside passes, outside fails, too coarse for sigma and a faint reference are n/a', () => {
  const targets = scaleTargets(
    result([row(10_000, 0.03, 1.1, 0.01, 0.001), row(40_000, 0.011, 2.3, 0.0015, 0.0004), row(160_000, 0.02, 4.5), row(640_000, 0.01, 9)]),
  );
  const named = (name: string) => targets.find((t) => t.name === name)!;
  expect(named('wave: E at 40k / E at 640k').pass).toBe(true);
  expect(named('wave: E at 160k / E at 640k').pass).toBe(false);
  expect(targetVerdict(named('wave: E at 160k / E at 640k'))).toMatch(/^FAIL/);
  // D at 40k: 0.0015 <= 2 x 0.0004 + 0.001
  expect(named('wave: D at 40k <= 2 D_plain + 0.001').pass).toBe(true);
  expect(targets.find((t) => t.name.includes('simplification'))!.pass).toBeNull();

  const coarse = scaleTargets(result([row(40_000, 0.03, 1.2, 0.01, 0.001), row(160_000, 0.01, 2), row(640_000, 0.01, 9)]));
  const band = coarse.find((t) => t.name === 'wave: E at 40k / E at 640k')!;
  expect(band.pass).toBeNull();
  expect(targetVerdict(band)).toMatch(/^too coarse for sigma: it spans 1\.20 < 1\.5/);
  // the D target has no such exception
  expect(coarse.find((t) => t.name.startsWith('wave: D at 40k'))!.pass).toBe(false);

  const faint = scaleTargets(result([row(40_000, 0.0004, 2), row(160_000, 0.0009, 4), row(640_000, 0.0002, 9)]));
  expect(faint.filter((t) => t.name.includes('/ E at 640k')).map(targetVerdict)).toEqual([
    'n/a: E at 640k is 0.0002 < 0.001',
    'n/a: E at 640k is 0.0002 < 0.001',
  ]);
  expect(scaleMarkdown(result([row(40_000, 0.0004, 2), row(640_000, 0.0002, 9)]))).toContain('| wave | 40000 | 40000 | 2.00 | 0.0004 |');
});
