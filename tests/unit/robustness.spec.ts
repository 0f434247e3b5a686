/**
 * The CPU geometry pipeline (prepareMesh: weld, normals, smoothing, metrics) on faulty and
 * extreme input: each case gives a clear error or a correct result, never NaN in an
 * attribute.
 */
import { test, expect } from '@playwright/test';
import { prepareMesh, recomputeSmoothedNormals, type PreparedMesh } from '../../src/geometry/prepareMesh.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import { allUnitAndFinite, angleStatsDegrees } from './support.ts';

function expectSound(prepared: PreparedMesh, label: string): void {
  expect(allUnitAndFinite(prepared.shadingNormals), `${label}: shading normals unit and finite`).toBe(true);
  expect(allUnitAndFinite(prepared.smoothedNormals), `${label}: smoothed normals unit and finite`).toBe(true);
  expect(prepared.positions.every(Number.isFinite), `${label}: positions finite`).toBe(true);
  expect(Number.isFinite(prepared.radius) && prepared.radius > 0, `${label}: radius ${prepared.radius}`).toBe(true);
  expect(Number.isFinite(prepared.meanEdgeLength) && prepared.meanEdgeLength > 0, `${label}: mean edge ${prepared.meanEdgeLength}`).toBe(
    true,
  );
  expect(prepared.center.every(Number.isFinite), `${label}: centre`).toBe(true);
  expect(
    prepared.indices.every((index) => index < prepared.vertexCount),
    `${label}: indices in range`,
  ).toBe(true);
}

/** Outward normal error against the sphere's analytic normal (position - centre). */
function sphereNormalError(prepared: PreparedMesh, center: [number, number, number]): number {
  const analytic = new Float32Array(prepared.positions.length);
  for (let o = 0; o < analytic.length; o += 3) {
    const x = prepared.positions[o] - center[0],
      y = prepared.positions[o + 1] - center[1],
      z = prepared.positions[o + 2] - center[2];
    const r = Math.hypot(x, y, z);
    analytic[o] = x / r;
    analytic[o + 1] = y / r;
    analytic[o + 2] = z / r;
  }
  return angleStatsDegrees(prepared.shadingNormals, analytic).max;
}

test('NaN or Inf coordinates: a clear error naming the vertex', () => {
  for (const bad of [NaN, Infinity, -Infinity]) {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
    positions[7] = bad;
    expect(() => prepareMesh(positions, new Uint32Array([0, 1, 2, 0, 2, 3]), { sigma: 2, detailSigma: 0 })).toThrow(
      /coordinate 1 of vertex 2 is not finite/,
    );
  }
  // also in an otherwise unused vertex: the file is broken, so say so
  const unused = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, NaN, 0, 0]);
  expect(() => prepareMesh(unused, new Uint32Array([0, 1, 2]), { sigma: 2, detailSigma: 0 })).toThrow(/not finite/);
});

test('indices out of range: a clear error', () => {
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  expect(() => prepareMesh(positions, new Uint32Array([0, 1, 3]), { sigma: 2, detailSigma: 0 })).toThrow(
    /index 3 out of range \(3 vertices\)/,
  );
  expect(() => prepareMesh(positions, new Uint32Array([0, 1, 0xffffffff]), { sigma: 2, detailSigma: 0 })).toThrow(/out of range/);
  expect(() => prepareMesh(positions, new Uint32Array([0, 1]), { sigma: 2, detailSigma: 0 })).toThrow(/not a multiple of 3/);
  expect(() => prepareMesh(new Float32Array([0, 0, 0, 1]), null, { sigma: 2, detailSigma: 0 })).toThrow(/not a multiple of 3|no triangles/);
});

test('zero-area faces: dropped when corners coincide, kept but without a normal when collinear; all zero-area is a clear error', () => {
  const sphere = createSphere(1, 2);
  const n = sphere.positions.length / 3;
  const positions = new Float32Array([...sphere.positions, 3, 0, 0, 3.5, 0, 0, 4, 0, 0]);
  const indices = new Uint32Array([...sphere.indices, 0, 0, 1, 2, 2, 2, n, n + 1, n + 2]);
  const prepared = prepareMesh(positions, indices, { sigma: 2, detailSigma: 0 });
  expectSound(prepared, 'zero-area faces');
  expect(prepared.triangleCount).toBe(sphere.indices.length / 3 + 1); // repeated-corner ones dropped, collinear kept
  // the sphere's own normals are unaffected
  expect(
    sphereNormalError(
      { ...prepared, positions: prepared.positions.slice(0, n * 3), shadingNormals: prepared.shadingNormals.slice(0, n * 3) },
      [0, 0, 0],
    ),
  ).toBeLessThan(3);
  // only zero-area triangles: nothing to shade
  expect(() =>
    prepareMesh(new Float32Array([0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]), new Uint32Array([0, 1, 2, 1, 2, 3]), { sigma: 2, detailSigma: 0 }),
  ).toThrow(/zero area|degenerate/);
});

test('a single triangle: its face normal everywhere', () => {
  const prepared = prepareMesh(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), null, { sigma: 2, detailSigma: 0 });
  expectSound(prepared, 'single triangle');
  expect(prepared.triangleCount).toBe(1);
  for (const normals of [prepared.shadingNormals, prepared.smoothedNormals]) {
    for (let o = 0; o < 9; o += 3) expect(Array.from(normals.slice(o, o + 3))).toEqual([0, 0, 1]);
  }
  expect(Array.from(recomputeSmoothedNormals(prepared, { sigma: 8, detailSigma: 0 }))).toEqual(Array.from(prepared.smoothedNormals));
});

test('a million identical vertices: a clear error, quickly', () => {
  const positions = new Float32Array(3 * 999_999).fill(0.25);
  const start = performance.now();
  expect(() => prepareMesh(positions, null, { sigma: 2, detailSigma: 0 })).toThrow(/no triangles left after welding/);
  const milliseconds = performance.now() - start;
  console.log(`999,999 identical vertices (333,333 triangles) rejected in ${milliseconds.toFixed(0)} ms`);
  expect(milliseconds).toBeLessThan(5000);
  // and a million identical vertices next to one real triangle: the triangle survives
  const withTriangle = new Float32Array(3 * 1_000_002).fill(0.25);
  withTriangle.set([0, 0, 0, 1, 0, 0, 0, 1, 0], 3 * 999_999);
  const prepared = prepareMesh(withTriangle, null, { sigma: 2, detailSigma: 0 });
  expectSound(prepared, 'million identical + one triangle');
  expect(prepared.triangleCount).toBe(1);
});

test('duplicated triangles, opposite-winding duplicates and inconsistent winding: unit normals, correct where defined', () => {
  const sphere = createSphere(1, 3);
  const doubled = prepareMesh(sphere.positions, new Uint32Array([...sphere.indices, ...sphere.indices]), { sigma: 2, detailSigma: 0 });
  expectSound(doubled, 'duplicated');
  expect(sphereNormalError(doubled, [0, 0, 0])).toBeLessThan(2);

  const flipped = new Uint32Array(sphere.indices.length);
  for (let t = 0; t < flipped.length; t += 3) flipped.set([sphere.indices[t], sphere.indices[t + 2], sphere.indices[t + 1]], t);
  // a two-sided surface: the face normals cancel, every vertex gets the fallback normal
  const twoSided = prepareMesh(sphere.positions, new Uint32Array([...sphere.indices, ...flipped]), { sigma: 2, detailSigma: 0 });
  expectSound(twoSided, 'opposite-winding duplicates');

  // every other triangle flipped: angle-weighted sums partly cancel; unit and finite anyway
  const mixed = sphere.indices.slice();
  for (let t = 0; t < mixed.length; t += 6) [mixed[t + 1], mixed[t + 2]] = [mixed[t + 2], mixed[t + 1]];
  const inconsistent = prepareMesh(sphere.positions, mixed, { sigma: 2, detailSigma: 0 });
  expectSound(inconsistent, 'inconsistent winding');
});

test('isolated vertices are dropped; non-manifold edges keep finite unit normals', () => {
  const sphere = createSphere(1, 2);
  const n = sphere.positions.length / 3;
  const isolated = prepareMesh(new Float32Array([...sphere.positions, 9, 9, 9, -9, 0, 0]), sphere.indices, { sigma: 2, detailSigma: 0 });
  expectSound(isolated, 'isolated vertices');
  expect(isolated.vertexCount).toBe(n);
  expect(isolated.radius).toBeCloseTo(1, 4); // the stray points do not count

  // three fins on one edge
  const fins = prepareMesh(
    new Float32Array([0, 0, 0, 0, 1, 0, 1, 0.5, 0, -1, 0.5, 0, 0, 0.5, 1]),
    new Uint32Array([0, 1, 2, 0, 1, 3, 0, 1, 4]),
    { sigma: 3, detailSigma: 0 },
  );
  expectSound(fins, 'non-manifold edge');
  expect(fins.triangleCount).toBe(3);
});

test('models 1e-6 and 1e6 across, and 1 across but 1e5 from the origin: same normals as at unit size', () => {
  const reference = prepareMesh(createSphere(1, 3).positions, createSphere(1, 3).indices, { sigma: 2, detailSigma: 0 });
  const lines: string[] = [];
  for (const [label, scale, offset] of [
    ['1e-6 across', 5e-7, 0],
    ['1e6 across', 5e5, 0],
    ['1 across, offset 1e5', 0.5, 1e5],
    ['1e-20 across', 5e-21, 0],
    ['1e30 across', 5e29, 0],
  ] as const) {
    const sphere = createSphere(1, 3);
    const positions = new Float32Array(sphere.positions.length);
    for (let i = 0; i < positions.length; i++) positions[i] = sphere.positions[i] * scale + offset;
    const prepared = prepareMesh(positions, sphere.indices, { sigma: 2, detailSigma: 0 });
    expectSound(prepared, label);
    expect(prepared.vertexCount, label).toBe(reference.vertexCount);
    const error = sphereNormalError(prepared, [offset, offset, offset]);
    const vsReference = angleStatsDegrees(prepared.smoothedNormals, reference.smoothedNormals).max;
    lines.push(
      `${label}: radius ${prepared.radius.toPrecision(4)}, max normal error ${error.toFixed(3)} deg, smoothed vs unit size ${vsReference.toFixed(3)} deg`,
    );
    // float32 positions near 1e5 are quantised to 2^-7 = 0.0078, i.e. 1.6 % of a radius of 0.5
    expect(error, label).toBeLessThan(offset ? 8 : 2);
    if (!offset) expect(vsReference, label).toBeLessThan(1e-3);
  }
  console.log(lines.join('\n'));
  // 1e-6 across at 1e5 from the origin is below float32's resolution there: everything welds away
  const sphere = createSphere(1, 3);
  const lost = new Float32Array(sphere.positions.length);
  for (let i = 0; i < lost.length; i++) lost[i] = sphere.positions[i] * 5e-7 + 1e5;
  expect(() => prepareMesh(lost, sphere.indices, { sigma: 2, detailSigma: 0 })).toThrow(/no triangles left after welding|zero area/);
});

test('sigma at its limits gives unit normals; invalid sigma is a clear error', () => {
  const sphere = createSphere(1, 2);
  for (const sigma of [0, 1e-9, 8])
    expectSound(prepareMesh(sphere.positions, sphere.indices, { sigma: sigma, detailSigma: 0 }), `sigma ${sigma}`);
  for (const sigma of [NaN, -1, Infinity])
    expect(() => prepareMesh(sphere.positions, sphere.indices, { sigma: sigma, detailSigma: 0 })).toThrow(/sigma/);
});
