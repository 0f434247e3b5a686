import { test, expect } from './support/test.ts';
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { CURVATURE_METHODS } from '../../src/settings/Settings.ts';
import { ESTIMATORS } from '../../src/report/sweep.ts';

test.setTimeout(600_000);

test('npm run report runs the tiny sweep end to end and writes sane results', async ({ baseURL }) => {
  const out = mkdtempSync(join(tmpdir(), 'report-'));
  const { stdout } = await promisify(execFile)('node', ['scripts/report.mjs', '--sweep', 'tiny', '--base-url', baseURL!, '--out', out], {
    timeout: 540_000,
  });
  expect(stdout).toContain('| target |');

  const result = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8'));
  expect(result.renderer).toMatch(/\S/);
  expect(result.rows).toHaveLength(2 * ESTIMATORS.length); // sphere and saddle x every estimator
  for (const row of result.rows) {
    expect(['gpu-timer-query', 'readpixels-wall-clock']).toContain(row.timing);
    expect(row.frameMilliseconds).toBeGreaterThan(0);
    expect(row.error.awayFromSilhouette.pixels).toBeGreaterThan(1_000);
    for (const value of [row.error.all.median, row.error.all.p95, row.error.all.rms, row.error.awayFromSilhouette.median])
      expect(Number.isFinite(value)).toBe(true);
    // away from the silhouette is a subset, so its tail can be no worse
    expect(row.error.awayFromSilhouette.pixels).toBeLessThan(row.error.all.pixels);
    if (row.estimator === 'vertex') expect(row.precomputeMilliseconds).toBeGreaterThan(0);
    else expect(row.precomputeMilliseconds).toBeNull();
  }
  const shapeOperatorSphere = result.rows.find(
    (r: { surface: string; estimator: string }) => r.surface === 'sphere' && r.estimator === 'shape-operator',
  );
  expect(shapeOperatorSphere.error.awayFromSilhouette.median).toBeLessThan(0.05);
  expect(result.invariance.map((r: { label: string }) => r.label)).toEqual([
    'as framed',
    'zoomed 2x',
    'model scaled by 1e6',
    'model scaled by 1e-6',
  ]);
  expect(result.targets).toHaveLength(6);
  // the small-case versions of the targets
  for (const target of result.targets) expect(target.pass, target.name).toBe(true);

  const csv = readFileSync(join(out, 'results.csv'), 'utf8').trim().split('\n');
  expect(csv).toHaveLength(1 + result.rows.length);
  const html = readFileSync(join(out, 'index.html'), 'utf8');
  // two curvature plots (sphere, saddle) and the sphere's picture-error plot
  expect((html.match(/<svg/g) ?? []).length).toBe(3);
  expect(html).toContain('Pareto front');
  expect(html).toContain('Picture quality');
  const summary = readFileSync(join(out, 'summary.md'), 'utf8');
  expect(summary).toContain('| surface | estimator |');
  expect(summary).toContain('| model | triangles | estimator | quad blockiness |');

  // the tiny picture-quality sweep: the sphere at 2.5k and bumpy, every estimator, 200x150
  const picture = result.pictureQuality;
  const estimators = [...CURVATURE_METHODS];
  expect(picture.rows.map((r: { model: string; estimator: string }) => `${r.model}/${r.estimator}`)).toEqual([
    ...estimators.map((e) => `sphere 2.5k/${e}`),
    'sphere 2.5k/analytic',
    ...estimators.map((e) => `bumpy/${e}`),
  ]);
  type Row = {
    model: string;
    estimator: string;
    blockiness: number;
    facetContrast: number;
    roughness: number;
    frameMilliseconds: number;
    pictureError: { mean: number; pixels: number } | null;
  };
  const row = (model: string, estimator: string): Row => picture.rows.find((r: Row) => r.model === model && r.estimator === estimator);
  for (const r of picture.rows as Row[]) {
    expect(Number.isFinite(r.roughness), `${r.model} ${r.estimator} roughness`).toBe(true);
    if (r.estimator === 'analytic') continue;
    expect(r.frameMilliseconds).toBeGreaterThan(0);
    expect(Number.isFinite(r.blockiness), `${r.model} ${r.estimator} blockiness`).toBe(true);
    // facet contrast needs triangles two pixels wide on screen: the sphere's at this size, not
    // bumpy's 82k at 200x150, where no edge qualifies (NaN, written as null); the full sweep at
    // 800x600 measures it everywhere
    if (r.model.startsWith('sphere')) expect(Number.isFinite(r.facetContrast), `${r.model} ${r.estimator} facet contrast`).toBe(true);
    if (r.model.startsWith('sphere')) {
      expect(r.pictureError!.pixels).toBeGreaterThan(5_000);
      expect(Number.isFinite(r.pictureError!.mean)).toBe(true);
    } else {
      expect(r.pictureError).toBeNull();
    }
  }
  // what the metrics are for: dFdx quads show, interpolated per-vertex curvature has none
  // (1.04 at this 200x150 size since n' is interpolated from the vertices; it was 1.05+ when formed per pixel)
  expect(row('bumpy', 'shape-operator').blockiness).toBeGreaterThan(1.03);
  expect(row('bumpy', 'shape-operator').blockiness).toBeGreaterThan(row('bumpy', 'vertex').blockiness + 0.02);
  expect(Math.abs(row('bumpy', 'vertex').blockiness - 1)).toBeLessThan(0.05);
  expect(row('sphere 2.5k', 'shape-operator').facetContrast).toBeGreaterThan(2);
  // the closed form has no facets to show: its roughness on the sphere (H = 1 everywhere) is 0
  expect(row('sphere 2.5k', 'analytic').roughness).toBe(0);
  expect(picture.crawl.map((c: { mode: string }) => c.mode)).toEqual(['blinn-phong', 'enhanced-blinn-phong']);
  for (const c of picture.crawl) {
    expect(c.crawl.temporal).toBeGreaterThan(0);
    expect(c.crawl.spatial).toBeGreaterThan(0);
  }
  // blockiness and facet contrast on both models, the crawl ratio on bumpy (pass or not: the
  // default's own test is tests/e2e/pictureQuality.spec.ts), roughness once the reference exists
  const names = picture.targets.map((t: { name: string }) => t.name);
  expect(names.filter((n: string) => /quad blockiness|facet contrast/.test(n))).toHaveLength(4);
  // where no qualifying pair exists (bumpy at 200x150) the facet contrast is not measured: n/a, not FAIL
  const bumpyFacets = picture.targets.find((t: { name: string }) => t.name.startsWith('bumpy') && t.name.includes('facet contrast'));
  expect(bumpyFacets.pass).toBeNull();
  expect(bumpyFacets.note).toMatch(/^n\/a: no triangle edge .* at 200x150/);
  expect(names.filter((n: string) => /crawl index/.test(n))).toHaveLength(1);
  expect(names.filter((n: string) => /roughness/.test(n)).length + picture.unchecked.length).toBeGreaterThan(0);
  const pictureCsv = readFileSync(join(out, 'picture-quality.csv'), 'utf8').trim().split('\n');
  expect(pictureCsv).toHaveLength(1 + picture.rows.length);

  // the shape-depiction methods on the same models, by the metrics of their luminance
  interface MethodRow {
    model: string;
    mode: string;
    blockiness: number;
    facetContrast: number;
    roughness: number;
    frameMilliseconds: number;
  }
  const methods = picture.methodRows as MethodRow[];
  const compared = ['blinn-phong', 'enhanced-blinn-phong', 'radiance-scaling', 'screen-space-cavity', 'exaggerated-shading'];
  expect(methods.map((r) => `${r.model}/${r.mode}`)).toEqual(
    ['sphere 2.5k', 'bumpy'].flatMap((model) => compared.map((mode) => `${model}/${mode}`)),
  );
  for (const r of methods) {
    for (const value of [r.blockiness, r.roughness, r.frameMilliseconds]) expect(Number.isFinite(value), `${r.model}/${r.mode}`).toBe(true);
    // facet contrast exists where triangles cover pixels (the sphere here, not bumpy's 82k triangles at 200x150), as for the estimators
    expect(Number.isFinite(r.facetContrast), `${r.model}/${r.mode} facet contrast`).toBe(
      Number.isFinite(row(r.model, 'vertex').facetContrast),
    );
    expect(r.roughness).toBeGreaterThan(0);
  }
  expect(Number.isFinite(methods[0].facetContrast)).toBe(true);
  // the enhancement adds detail to the luminance: rougher than plain Blinn-Phong on bumpy
  const methodRow = (mode: string) => methods.find((r) => r.model === 'bumpy' && r.mode === mode)!;
  expect(methodRow('enhanced-blinn-phong').roughness).toBeGreaterThan(methodRow('blinn-phong').roughness);
  const report = readFileSync(join(out, 'summary.md'), 'utf8');
  expect(report).toContain('| model | triangles | method | quad blockiness of L |');
  expect(report).not.toMatch(/\| n\/a \| [\d.]+ \| FAIL \|/);

  // the tiny scale section (issue 24): the wave at 10k, 40k and 160k (the reference), one noisy surface
  interface ScaleRow {
    model: string;
    tessellation: number;
    e: number;
    d: number | null;
    dPlain: number | null;
    mesh: { sigmaEdgeLengths: number; meanEdgeLength: number; radius: number };
  }
  const scale = result.scale;
  expect(scale.rows.map((r: ScaleRow) => `${r.model} ${r.tessellation}`)).toEqual(['wave 10000', 'wave 40000', 'wave 160000']);
  for (const r of scale.rows as ScaleRow[]) {
    expect(r.e, `E of wave ${r.tessellation}`).toBeGreaterThan(0.001);
    expect(r.mesh.meanEdgeLength).toBeGreaterThan(0);
    // a finer mesh has shorter edges, so the same sigma spans more of them
    if (r.tessellation !== 160_000) {
      expect(r.d).toBeGreaterThan(0);
      expect(r.dPlain).toBeGreaterThan(0);
    }
  }
  expect(scale.rows[0].mesh.meanEdgeLength).toBeGreaterThan(1.9 * scale.rows[1].mesh.meanEdgeLength);
  expect(scale.noise.length).toBeGreaterThan(0);
  for (const n of scale.noise) {
    expect(n.noisyPlain).toBeGreaterThan(0);
    expect(Number.isFinite(n.gain)).toBe(true);
  }
  type ScaleTarget = { name: string; pass: boolean | null; note: string };
  const scaleTargets = scale.targets as ScaleTarget[];
  // the band where sigma spans under 1.5 edge lengths, and the scan this sweep does not load, are not FAIL
  for (const r of scale.rows.slice(0, 2) as ScaleRow[]) {
    const band = scaleTargets.find((t) => t.name === `wave: E at ${r.tessellation / 1000}k / E at 160k`)!;
    if (r.mesh.sigmaEdgeLengths < 1.5) {
      expect(band.pass).toBeNull();
      expect(band.note).toMatch(/^too coarse for sigma/);
    } else expect(typeof band.pass).toBe('boolean');
  }
  expect(scaleTargets.find((t) => t.name.includes('simplification'))!.note).toMatch(/^n\/a: the tiny sweep loads no scan/);
  expect(scaleTargets.filter((t) => /noise gain/.test(t.name))).toHaveLength(1);
  expect(report).toContain('## Scale (issue 24): 200x150');
  expect(html).toContain('Scale (issue 24)');
});
