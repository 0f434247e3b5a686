/** The report's displacement noise (issue 24): along the normals, bounded, seeded, deterministic. */

import { test, expect } from '@playwright/test';
import { areaWeightedNormals, displaceAlongNormals, seededRandom } from '../../src/models/surfaceNoise.ts';
import { TEST_SURFACES } from '../../src/models/curvatureTestSurfaces.ts';

test('the generator is seeded: the same seed repeats, another differs, values in [0, 1)', () => {
  const draw = (seed: number) => Array.from({ length: 1000 }, seededRandom(seed));
  expect(draw(7)).toEqual(draw(7));
  expect(draw(7)).not.toEqual(draw(8));
  const values = draw(3);
  expect(Math.min(...values)).toBeGreaterThanOrEqual(0);
  expect(Math.max(...values)).toBeLessThan(1);
  const mean = values.reduce((a, b) => a + b, 0) / values.length;
  expect(Math.abs(mean - 0.5)).toBeLessThan(0.05);
});

test('a sphere is displaced along its normals by at most the amplitude, and not all alike', () => {
  const { positions, indices } = TEST_SURFACES.sphere.build(10_000);
  const amplitude = 0.001;
  const noisy = displaceAlongNormals(positions, indices, amplitude, 1);
  expect(Buffer.from(displaceAlongNormals(positions, indices, amplitude, 1).buffer).equals(Buffer.from(noisy.buffer))).toBe(true);
  const normals = areaWeightedNormals(positions, indices);
  const offsets: number[] = [];
  let across = 0;
  for (let v = 0; v < positions.length; v += 3) {
    const d = [0, 1, 2].map((k) => noisy[v + k] - positions[v + k]);
    const along = d[0] * normals[v] + d[1] * normals[v + 1] + d[2] * normals[v + 2];
    across = Math.max(across, Math.hypot(d[0] - along * normals[v], d[1] - along * normals[v + 1], d[2] - along * normals[v + 2]));
    offsets.push(along);
  }
  // the move is along n (float32 rounding of unit-sized coordinates aside), at most the amplitude
  expect(across).toBeLessThan(1e-6);
  expect(Math.max(...offsets.map(Math.abs))).toBeLessThanOrEqual(amplitude * (1 + 1e-3));
  // uniform in [-a, a]: the mean |offset| is a / 2 and both signs occur
  const meanAbs = offsets.reduce((s, o) => s + Math.abs(o), 0) / offsets.length;
  expect(meanAbs / amplitude).toBeGreaterThan(0.45);
  expect(meanAbs / amplitude).toBeLessThan(0.55);
  expect(offsets.filter((o) => o > 0).length / offsets.length).toBeGreaterThan(0.45);
  // the sphere's outward normals: unit length and radial
  for (let v = 0; v < 30; v += 3) {
    const r = Math.hypot(positions[v], positions[v + 1], positions[v + 2]);
    expect(
      Math.abs((normals[v] * positions[v] + normals[v + 1] * positions[v + 1] + normals[v + 2] * positions[v + 2]) / r),
    ).toBeGreaterThan(0.999);
  }
  expect(Buffer.from(displaceAlongNormals(positions, indices, 0, 1).buffer).equals(Buffer.from(positions.buffer))).toBe(true);
});
