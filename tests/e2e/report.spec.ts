import { test, expect } from '@playwright/test';
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';

test.setTimeout(600_000);

test('npm run report runs the tiny sweep end to end and writes sane results', async ({ baseURL }) => {
  const out = mkdtempSync(join(tmpdir(), 'report-'));
  const { stdout } = await promisify(execFile)('node', ['scripts/report.mjs', '--sweep', 'tiny', '--base-url', baseURL!, '--out', out], { timeout: 540_000 });
  expect(stdout).toContain('| target |');

  const result = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8'));
  expect(result.renderer).toMatch(/\S/);
  expect(result.rows).toHaveLength(2 * 4); // sphere and saddle x four estimators
  for (const row of result.rows) {
    expect(['gpu-timer-query', 'readpixels-wall-clock']).toContain(row.timing);
    expect(row.frameMilliseconds).toBeGreaterThan(0);
    expect(row.error.awayFromSilhouette.pixels).toBeGreaterThan(1_000);
    for (const value of [row.error.all.median, row.error.all.p95, row.error.all.rms, row.error.awayFromSilhouette.median]) expect(Number.isFinite(value)).toBe(true);
    // away from the silhouette is a subset, so its tail can be no worse
    expect(row.error.awayFromSilhouette.pixels).toBeLessThan(row.error.all.pixels);
    if (row.estimator === 'vertex') expect(row.precomputeMilliseconds).toBeGreaterThan(0);
    else expect(row.precomputeMilliseconds).toBeNull();
  }
  const shapeOperatorSphere = result.rows.find((r: { surface: string; estimator: string }) => r.surface === 'sphere' && r.estimator === 'shape-operator');
  expect(shapeOperatorSphere.error.awayFromSilhouette.median).toBeLessThan(0.05);
  expect(result.invariance.map((r: { label: string }) => r.label)).toEqual(['as framed', 'zoomed 2x', 'model scaled by 1e6', 'model scaled by 1e-6']);
  expect(result.targets).toHaveLength(6);
  // the small-case versions of the targets
  for (const target of result.targets) expect(target.pass, target.name).toBe(true);

  const csv = readFileSync(join(out, 'results.csv'), 'utf8').trim().split('\n');
  expect(csv).toHaveLength(1 + result.rows.length);
  const html = readFileSync(join(out, 'index.html'), 'utf8');
  expect((html.match(/<svg/g) ?? []).length).toBe(2);
  expect(html).toContain('Pareto front');
  expect(readFileSync(join(out, 'summary.md'), 'utf8')).toContain('| surface | estimator |');
});
