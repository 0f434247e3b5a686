import { test, expect } from './support/test.ts';
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { MODE_IDS } from '../../src/settings/modes.ts';

test.setTimeout(900_000);

const MODES = MODE_IDS;

interface FrameCase {
  label: string;
  medianMs: number;
  toFloor: number;
  toBlinnPhong: number;
  wallClockMedianMs: number;
  attributes: string[];
}

function checkFrames(block: { timing: string; cases: FrameCase[] }) {
  expect(['gpu-timer-query', 'readpixels-wall-clock']).toContain(block.timing);
  // the modes with the default estimator (vertex), then enhanced Blinn-Phong with each other one
  expect(block.cases.map((c) => c.label)).toEqual([
    'flat-colour floor',
    ...MODES,
    'enhanced-blinn-phong/shape-operator',
    'enhanced-blinn-phong/hessian',
    'enhanced-blinn-phong/vertex-exact',
    'enhanced-blinn-phong/seed',
  ]);
  for (const c of block.cases) {
    for (const value of [c.medianMs, c.toFloor, c.toBlinnPhong, c.wallClockMedianMs]) {
      expect(Number.isFinite(value), c.label).toBe(true);
      expect(value, c.label).toBeGreaterThan(0);
    }
  }
  const byLabel = Object.fromEntries(block.cases.map((c) => [c.label, c]));
  expect(byLabel['flat-colour floor'].toFloor).toBe(1);
  expect(byLabel['blinn-phong'].toBlinnPhong).toBe(1);
  // what each case drew: the smoothed normal only where sharpening is on, the vertex curvature only for its estimator
  expect(byLabel['flat-colour floor'].attributes).toEqual(['position']);
  expect(byLabel['blinn-phong'].attributes).not.toContain('smoothNormal');
  expect(byLabel['enhanced-blinn-phong'].attributes).toContain('smoothNormal');
  expect(byLabel['enhanced-blinn-phong'].attributes).toContain('sharpeningCurvature');
  expect(byLabel['enhanced-blinn-phong/shape-operator'].attributes).toContain('smoothNormal');
  expect(byLabel['enhanced-blinn-phong/shape-operator'].attributes).not.toContain('sharpeningCurvature');
}

test('npm run bench --quick runs end to end and writes sane results', async ({ baseURL }) => {
  const out = mkdtempSync(join(tmpdir(), 'bench-'));
  const dist = process.env.PW_OUT_DIR ?? 'dist';
  const { stdout } = await promisify(execFile)(
    'node',
    ['scripts/bench.mjs', '--quick', '--base-url', baseURL!, '--dist', dist, '--out', out],
    { timeout: 840_000, maxBuffer: 1 << 24 },
  );
  expect(stdout).toContain('| target | measured | result |');
  expect(stdout).toContain('renderer: ');

  const r = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8'));
  expect(r.quick).toBe(true);
  expect(r.renderer).toMatch(/\S/);
  expect(r.pageErrors).toEqual([]);

  checkFrames(r.fill);
  expect(r.fill.model.triangleCount).toBeLessThanOrEqual(10_000 * 1.05);
  expect(r.fill.model.floorTriangles).toBe(r.fill.model.triangleCount);
  expect(r.fill.model.coverage).toBeGreaterThan(0.1);
  if (r.vertex.skipped) expect(r.vertex.skipped).toMatch(/armadillo\.obj/);
  else {
    checkFrames(r.vertex);
    expect(r.vertex.model.triangleCount).toBeGreaterThan(90_000);
    expect(r.vertex.model.floorTriangles).toBe(r.vertex.model.triangleCount);
  }

  // every variant drawn above, with its compiled source and a compile time
  expect(r.variants.length).toBeGreaterThanOrEqual(MODES.length);
  for (const v of r.variants) {
    expect(v.vertexChars).toBeGreaterThan(100);
    expect(v.fragmentChars).toBeGreaterThan(100);
    expect(v.compileMedianMs).toBeGreaterThan(0);
  }
  const plain = r.variants.find((v: { name: string }) => v.name === 'shading[STYLE_BLINN_PHONG]');
  const enhanced = r.variants.find(
    (v: { name: string }) =>
      v.name.includes('STYLE_BLINN_PHONG') &&
      v.name.includes('USE_SHARPENING') &&
      !v.name.includes('CURVATURE_METHOD') &&
      !v.name.includes('MEASURE'),
  );
  expect(plain && enhanced).toBeTruthy();

  // start-up against the floor page: both pages drew, the app's first picture came no later than ready()
  for (const temperature of ['cold', 'warm']) {
    const [floor, app] = [r.startup.samples.floor[temperature][0], r.startup.samples.app[temperature][0]];
    expect(floor.finalMs).toBeGreaterThan(0);
    expect(floor.firstPictureMs).toBeGreaterThan(0);
    expect(app.firstPictureMs).toBeGreaterThan(0);
    expect(app.firstPictureMs).toBeLessThanOrEqual(app.finalMs);
    expect(r.startup.summary[temperature].readyToFloor).toBeGreaterThan(0);
  }

  expect(r.bundle.chunks.length).toBeGreaterThan(1);
  for (const c of r.bundle.chunks) expect(c.gzip).toBeLessThan(c.raw);
  expect(r.initialJs.files.length).toBeGreaterThan(0);
  expect(r.initialJs.gzip).toBeGreaterThan(r.initialJs.mainThreadGzip - 1);
  expect(r.threeFloor.gzip).toBeGreaterThan(50_000); // three's renderer is not small
  expect(r.threeFloor.gzip).toBeLessThanOrEqual(r.threeFloor.wholeModuleBuild.gzip);

  expect(r.normals.triangles).toBeGreaterThan(100_000);
  for (const key of ['three', 'sigma0', 'sigma2', 'sigma2Cached']) expect(r.normals.medianMs[key]).toBeGreaterThan(0);
  // n_s at the default and the largest sigma (issue 24): the larger costs more products
  expect(r.scaleSmoothing.triangles).toBeGreaterThan(100_000); // --quick: about 125k
  expect(r.scaleSmoothing.degrees.largestSigma).toBeGreaterThan(r.scaleSmoothing.degrees.defaultSigma);
  for (const key of ['defaultSigma', 'largestSigma']) expect(r.scaleSmoothing.medianMs[key]).toBeGreaterThan(0);

  // render on demand: nothing drawn while idle, frames while orbiting
  const [idle, orbit, after] = r.idle.app;
  expect(idle.rafCallbacks).toBe(0);
  expect(after.rafCallbacks).toBe(0);
  expect(orbit.rafCallbacks).toBeGreaterThan(0);
  expect(r.idle.rendererInfo[0].rendererFrames).toBe(0);
  expect(r.idle.rendererInfo[1].rendererFrames).toBeGreaterThan(0);

  // a probe in blinn-phong uploads no index and no more than n_s, K(n), K(n_s)
  expect(r.uploads.load.indexBytes).toBe(12 * r.uploads.model.triangleCount);
  expect(r.uploads.probe.indexBytes).toBe(0);
  expect(r.uploads.probe.vertexBytes).toBeLessThanOrEqual(r.uploads.probe.neededBytes);

  // per-vertex curvature precompute: every case timed, sigma rows for 1, 2, 4 (ratios are not asserted: no timed tests)
  const c = r.curvature;
  expect(c.triangles).toBeGreaterThan(90_000);
  if (c.substitute) expect(c.substitute).toMatch(/armadillo\.obj/);
  expect(c.sigmas).toEqual([1, 2, 4]);
  for (const key of [
    'peer',
    'meanCurvatures',
    'operatorAtLoad',
    'vertexCurvature',
    'vertexCurvatureBefore',
    'weldSoup',
    'sigma1',
    'sigma2',
    'sigma4',
    'smoothing4',
    'curvature4',
    'keptOperator4',
  ]) {
    expect(c.medianMs[key], key).toBeGreaterThan(0);
  }
  for (const samples of Object.values(c.samplesMs) as number[][]) expect(samples).toHaveLength(c.repetitions);
  expect(Number.isFinite(c.peerToMeanCurvatures)).toBe(true);
  expect(stdout).toContain('## Per-vertex curvature precompute');

  // the big binary PLY: both paths drew the whole welded mesh, every stage of ours was shown, memory was read
  const big = r.bigMesh;
  expect(big.file.triangleCount).toBe(500_000); // --quick: 500 x 500 quads
  for (const which of ['three', 'app']) {
    for (const s of big.samples[which]) {
      expect(s.vertexCount).toBe(big.file.vertexCount);
      expect(s.triangleCount).toBe(big.file.triangleCount);
      expect(s.totalMs).toBeGreaterThan(0);
    }
  }
  const appStages = big.samples.app[0].stages.map(([name]: [string]) => name);
  for (const stage of ['reading PLY', 'welding', 'shading normals', 'smoothed normals']) expect(appStages).toContain(stage);
  expect(stdout).toContain('## Big mesh');

  expect(r.targets).toHaveLength(16);
  for (const t of r.targets) expect([true, false, null]).toContain(t.pass);
});
