import { test, expect } from '@playwright/test';
import { applyMeanCurvatureOperator, computeMeanCurvatures, meanCurvatureOperator } from '../../src/geometry/meanCurvature.ts';
import { computeVertexCurvature } from '../../src/geometry/vertexCurvature.ts';
import { computeShadingNormals } from '../../src/geometry/vertexNormals.ts';
import { TEST_SURFACES, TEST_SURFACE_IDS } from '../../src/models/curvatureTestSurfaces.ts';
import { prepareMesh, type PreparedMesh } from '../../src/geometry/prepareMesh.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { builtinModel } from '../../src/models/builtinModels.ts';
import { MODEL_IDS, type ModelId } from '../../src/settings/Settings.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { smoothingOf } from '../../src/settings/smoothing.ts';
import { referenceVertexCurvature } from './referenceVertexCurvature.ts';
import { loadObj, missingModelMessage, modelPath } from './support.ts';

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

for (const id of TEST_SURFACE_IDS) {
  test(`vertex curvature tensor on the ${id} matches the closed form`, () => {
    const surface = TEST_SURFACES[id];
    const mesh = surface.build(40_000);
    const normals = computeShadingNormals(mesh);
    const { meanCurvature } = computeVertexCurvature(mesh, normals);
    const errors: number[] = [];
    const vertexCount = mesh.positions.length / 3;
    for (let v = 0; v < vertexCount; v++) {
      const [x, y, z] = [mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]];
      // patches: stay off the boundary, where one-sided fits are biased
      if ((id === 'saddle' || id === 'wave') && (Math.abs(x) > 0.95 || Math.abs(y) > 0.95)) continue;
      // capsule: stay off the seam between cylinder and caps, where H jumps
      if (id === 'capsule' && Math.abs(Math.abs(y) - 0.6) < 0.05) continue;
      errors.push(Math.abs(meanCurvature[v] - surface.meanCurvature(x, y, z)) / surface.curvatureScale);
    }
    expect(errors.every(Number.isFinite)).toBe(true);
    const medianError = median(errors);
    console.log(`${id}: median relative error ${(100 * medianError).toFixed(3)} % over ${errors.length} vertices`);
    expect(medianError).toBeLessThan(0.02);
  });
}

test('vertex curvature is signed: convex sphere > 0, the torus inner ring < 0', () => {
  const sphere = TEST_SURFACES.sphere.build(10_000);
  const sphereCurvature = computeVertexCurvature(sphere, computeShadingNormals(sphere)).meanCurvature;
  expect(Math.min(...sphereCurvature)).toBeGreaterThan(0);
  const torus = TEST_SURFACES.torus.build(10_000);
  const torusCurvature = computeVertexCurvature(torus, computeShadingNormals(torus)).meanCurvature;
  let innerNegative = 0;
  let inner = 0;
  for (let v = 0; v < torusCurvature.length; v++) {
    if (Math.hypot(torus.positions[3 * v], torus.positions[3 * v + 1]) < 0.45) {
      inner++;
      if (torusCurvature[v] < 0) innerNegative++;
    }
  }
  expect(inner).toBeGreaterThan(50);
  expect(innerNegative).toBe(inner);
});

// ---------- the fast implementation against the straightforward one it replaced ----------

/** The models the app ships (analytic ones at the default tessellation) and the shared armadillo. */
const AGREEMENT_MODELS = [
  ...MODEL_IDS.map((id) => ({ name: id, file: null as string | null })),
  { name: 'armadillo.obj', file: 'armadillo.obj' },
];

async function preparedModel(name: string, file: string | null): Promise<PreparedMesh | null> {
  if (file !== null) {
    const path = modelPath(file);
    if (path === null) return null;
    const raw = loadObj(path);
    return prepareMesh(raw.positions, raw.indices, smoothingOf(DEFAULT_SETTINGS));
  }
  const raw = await builtinModel(name as ModelId, DEFAULT_SETTINGS.tessellation);
  return prepareMesh(raw.positions, raw.indices, smoothingOf(DEFAULT_SETTINGS));
}

/**
 * Largest |a - b| / max(1e-6 |b|, floor) over the vertices: <= 1 means within 1e-6
 * relative or `floor` absolute. Also the largest |a - b| and the largest |a - b| / |b|.
 */
function worstDeviation(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  floor = 1e-9,
): { worst: number; maxAbsolute: number; maxRelative: number } {
  let worst = 0;
  let maxAbsolute = 0;
  let maxRelative = 0;
  for (let i = 0; i < expected.length; i++) {
    const difference = Math.abs(actual[i] - expected[i]);
    if (!(difference <= Number.MAX_VALUE)) return { worst: Infinity, maxAbsolute: Infinity, maxRelative: Infinity }; // NaN
    worst = Math.max(worst, difference / Math.max(1e-6 * Math.abs(expected[i]), floor));
    maxAbsolute = Math.max(maxAbsolute, difference);
    if (expected[i] !== 0) maxRelative = Math.max(maxRelative, difference / Math.abs(expected[i]));
  }
  return { worst, maxAbsolute, maxRelative };
}

function maxMagnitude(values: ArrayLike<number>): number {
  let max = 0;
  for (let i = 0; i < values.length; i++) max = Math.max(max, Math.abs(values[i]));
  return max;
}

/** The normals renormalised in double precision: exactly unit, so the reference's vertex frames are orthonormal. */
function unitInDouble(normals: Float32Array): Float32Array {
  const unit = new Float64Array(normals.length);
  for (let o = 0; o < normals.length; o += 3) {
    const length = Math.hypot(normals[o], normals[o + 1], normals[o + 2]);
    for (let k = 0; k < 3; k++) unit[o + k] = normals[o + k] / length;
  }
  return unit as unknown as Float32Array; // both implementations only index it
}

for (const { name, file } of AGREEMENT_MODELS) {
  test(`fast vertex curvature equals the reference implementation on ${name} (n and n_s)`, async () => {
    const prepared = await preparedModel(name, file);
    test.skip(prepared === null, missingModelMessage(file ?? ''));
    const mesh = prepared!;
    const fields = { n: mesh.shadingNormals, n_s: mesh.smoothedNormals };
    const means = computeMeanCurvatures(mesh, [fields.n, fields.n_s]);
    const operator = meanCurvatureOperator(mesh);
    for (const [k, [fieldName, normals]] of Object.entries(fields).entries()) {
      const reference = referenceVertexCurvature(mesh, normals);
      // the reference gives a curvature that is not flat everywhere: the comparison means something
      const scale = maxMagnitude(reference.meanCurvature);
      expect(scale).toBeGreaterThan(1e-3);
      const fast = computeVertexCurvature(mesh, normals);
      const mean = worstDeviation(fast.meanCurvature, reference.meanCurvature);
      const gaussian = worstDeviation(fast.gaussianCurvature, reference.gaussianCurvature);
      expect(mean.worst, 'mean curvature').toBeLessThanOrEqual(1);
      expect(gaussian.worst, 'Gaussian curvature').toBeLessThanOrEqual(1);

      // computeMeanCurvatures needs no vertex frame (the trace is rotation-invariant). The
      // reference's frames come from float32 normals, unit to ~6e-8, which perturbs its trace
      // by ~1e-7 of the face curvatures: so against float32 fields the two agree to 1e-6
      // relative or 1e-6 of the model's largest |H| absolute, and with normals that are unit
      // in double precision to 1e-6 relative or 1e-9 of the largest |H|.
      const shared = worstDeviation(means[k], reference.meanCurvature, 1e-6 * scale);
      const unit = unitInDouble(normals);
      const [sharedUnit] = computeMeanCurvatures(mesh, [unit]);
      const referenceUnit = referenceVertexCurvature(mesh, unit).meanCurvature;
      const exact = worstDeviation(sharedUnit, referenceUnit, 1e-9 * scale);
      console.log(
        `${name} ${fieldName} (${mesh.vertexCount} vertices, max |H| ${scale.toPrecision(3)}): computeVertexCurvature max |dH| ${mean.maxAbsolute.toExponential(2)}, ` +
          `max |dK| ${gaussian.maxAbsolute.toExponential(2)}; computeMeanCurvatures max |dH| ${shared.maxAbsolute.toExponential(2)} ` +
          `(${(shared.maxAbsolute / scale).toExponential(2)} of max |H|), with unit-in-double normals ${exact.maxAbsolute.toExponential(2)} ` +
          `(${(exact.maxAbsolute / scale).toExponential(2)} of max |H|)`,
      );
      expect(shared.worst, 'computeMeanCurvatures, float32 normals').toBeLessThanOrEqual(1);
      expect(exact.worst, 'computeMeanCurvatures, unit normals').toBeLessThanOrEqual(1);
      // the kept operator (for later sigma changes) gives what computeMeanCurvatures gives
      const kept = worstDeviation(applyMeanCurvatureOperator(operator, mesh, normals), means[k], 1e-9 * scale);
      expect(kept.worst, 'applyMeanCurvatureOperator').toBeLessThanOrEqual(1);
    }
  });
}

test('computeMeanCurvatures summed in float32 (a big mesh in the Worker) agrees with float64 to 1e-5 of the largest |H|', () => {
  const wave = TEST_SURFACES.wave.build(40_000);
  const normals = computeShadingNormals(wave);
  const inward = normals.map((x) => -x);
  const [outer, inner] = computeMeanCurvatures(wave, [normals, inward]);
  const [outer32, inner32] = computeMeanCurvatures(wave, [normals, inward], 'float32');
  const scale = maxMagnitude(outer);
  expect(scale).toBeGreaterThan(1);
  expect(worstDeviation(outer32, outer, 1e-5 * scale).worst).toBeLessThanOrEqual(1);
  expect(worstDeviation(inner32, inner, 1e-5 * scale).worst).toBeLessThanOrEqual(1);
  // and it is not the float64 result by another name
  expect(Array.from(outer32)).not.toEqual(Array.from(outer));
});

test('computeMeanCurvatures gives each field its own curvature, in the order given', () => {
  const sphere = TEST_SURFACES.sphere.build(5_000);
  const normals = computeShadingNormals(sphere);
  // the inward normal field of the same sphere bends the other way: H flips sign
  const inward = normals.map((x) => -x);
  const [outer, inner, again] = computeMeanCurvatures(sphere, [normals, inward, normals]);
  const radius = Math.hypot(sphere.positions[0], sphere.positions[1], sphere.positions[2]);
  expect(Math.abs(median(Array.from(outer, (h) => h * radius)) - 1)).toBeLessThan(0.01);
  const scaled = Array.from(outer, (h) => h * radius);
  expect(Math.min(...scaled)).toBeGreaterThan(0.9);
  expect(Math.max(...scaled)).toBeLessThan(1.1);
  expect(maxMagnitude(inner.map((h, v) => h + outer[v]))).toBeLessThan(1e-6);
  expect(Array.from(again)).toEqual(Array.from(outer));
  expect(computeMeanCurvatures(sphere, [])).toEqual([]);
});

test('a normal field of the wrong length is refused with a message naming both lengths', () => {
  const sphere = TEST_SURFACES.sphere.build(500);
  const short = new Float32Array(sphere.positions.length - 3);
  expect(() => computeVertexCurvature(sphere, short)).toThrow(/normal field has \d+ values, the mesh has \d+/);
  expect(() => computeMeanCurvatures(sphere, [computeShadingNormals(sphere), short])).toThrow(RangeError);
  expect(() => applyMeanCurvatureOperator(meanCurvatureOperator(sphere), sphere, short)).toThrow(
    /normal field has \d+ values, the mesh has \d+/,
  );
});

// The geometry Worker gives a mesh's arrays away after building its operator and gets copies
// back later: the operator must read the mesh it is applied to, not the arrays it was made from.
test('a kept operator reads the index array it is applied with, and refuses another mesh', () => {
  const sphere = createSphere(1, 3);
  const normals = computeShadingNormals(sphere);
  const operator = meanCurvatureOperator(sphere);
  const expected = applyMeanCurvatureOperator(operator, sphere, normals);
  const copies = { positions: sphere.positions.slice(), indices: sphere.indices.slice() };
  structuredClone(sphere.indices, { transfer: [sphere.indices.buffer] }); // given away: detached
  expect(Array.from(applyMeanCurvatureOperator(operator, copies, normals))).toEqual(Array.from(expected));
  expect(() => applyMeanCurvatureOperator(operator, { ...copies, indices: copies.indices.subarray(3) }, normals)).toThrow(
    /made for \d+ faces/,
  );
});
