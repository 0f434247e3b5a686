import { test, expect } from '@playwright/test';
import { computeVertexCurvature } from '../../src/geometry/vertexCurvature.ts';
import { computeShadingNormals } from '../../src/geometry/vertexNormals.ts';
import { TEST_SURFACES, TEST_SURFACE_IDS } from '../../src/geometry/curvatureTestSurfaces.ts';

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
