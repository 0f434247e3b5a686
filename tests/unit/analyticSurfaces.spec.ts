/** Icosphere and torus generators: counts, exact normals, orientation, welded closed surfaces. */

import { test, expect } from '@playwright/test';
import { createSphere, createTorus, torusMeanCurvature } from '../../src/models/analyticSurfaces.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';

/** Every edge is shared by exactly two triangles, used once in each direction. */
function isClosedManifold(mesh: IndexedMesh): boolean {
  const vertexCount = mesh.positions.length / 3;
  const directedEdges = new Set<number>();
  for (let t = 0; t < mesh.indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const key = mesh.indices[t + k] * vertexCount + mesh.indices[t + ((k + 1) % 3)];
      if (directedEdges.has(key)) return false;
      directedEdges.add(key);
    }
  }
  for (const key of directedEdges) {
    const from = Math.floor(key / vertexCount),
      to = key % vertexCount;
    if (!directedEdges.has(to * vertexCount + from)) return false;
  }
  return true;
}

/** Number of vertices reachable from vertex 0 over edges. */
function connectedVertexCount(mesh: IndexedMesh): number {
  const rings = Array.from({ length: mesh.positions.length / 3 }, () => [] as number[]);
  for (let c = 0; c < mesh.indices.length; c++) {
    const t = c - (c % 3);
    for (let k = 0; k < 3; k++) if (t + k !== c) rings[mesh.indices[c]].push(mesh.indices[t + k]);
  }
  const seen = new Uint8Array(rings.length);
  const stack = [0];
  seen[0] = 1;
  let count = 1;
  while (stack.length > 0) {
    const v = stack.pop()!;
    for (const n of rings[v]) {
      if (!seen[n]) {
        seen[n] = 1;
        count++;
        stack.push(n);
      }
    }
  }
  return count;
}

/** Fraction of triangles whose face normal agrees with the analytic normal at their corners. */
function outwardFraction(surface: IndexedMesh & { normals: Float32Array }): number {
  const { positions: p, indices, normals } = surface;
  let outward = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t] * 3,
      b = indices[t + 1] * 3,
      c = indices[t + 2] * 3;
    const ab = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
    const ac = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    const face = [ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]];
    if (face[0] * normals[a] + face[1] * normals[a + 1] + face[2] * normals[a + 2] > 0) outward++;
  }
  return outward / (indices.length / 3);
}

test('icosphere counts, radius and exact normals', () => {
  for (const level of [0, 1, 5]) {
    const sphere = createSphere(2, level);
    expect(sphere.indices.length / 3).toBe(20 * 4 ** level);
    expect(sphere.positions.length / 3).toBe(10 * 4 ** level + 2);
    // Worst deviations, asserted once (an expect per vertex is slow).
    let radiusError = 0,
      normalError = 0;
    for (let o = 0; o < sphere.positions.length; o += 3) {
      const radius = Math.hypot(sphere.positions[o], sphere.positions[o + 1], sphere.positions[o + 2]);
      radiusError = Math.max(radiusError, Math.abs(radius - 2));
      for (let axis = 0; axis < 3; axis++) {
        normalError = Math.max(normalError, Math.abs(sphere.normals[o + axis] * 2 - sphere.positions[o + axis]));
      }
    }
    expect(radiusError, `level ${level}`).toBeLessThan(1e-6);
    expect(normalError, `level ${level}`).toBeLessThan(1e-6);
  }
  expect(createSphere(1, 5).indices.length / 3).toBe(20480);
  expect(() => createSphere(1, 8)).toThrow(RangeError);
  expect(() => createSphere(1, 1.5)).toThrow(RangeError);
  expect(() => createSphere(0, 1)).toThrow(RangeError);
});

test('icosphere is welded, closed, connected and outward-facing', () => {
  const sphere = createSphere(1, 4);
  expect(weldVertices(sphere.positions, sphere.indices).positions.length).toBe(sphere.positions.length);
  expect(isClosedManifold(sphere)).toBe(true);
  expect(connectedVertexCount(sphere)).toBe(sphere.positions.length / 3);
  expect(outwardFraction(sphere)).toBe(1);
});

test('torus: z is the symmetry axis, normals are exact, surface is welded, closed and outward', () => {
  const R = 1.5,
    r = 0.5;
  const torus = createTorus(R, r, 48, 24);
  expect(torus.positions.length / 3).toBe(48 * 24);
  expect(torus.indices.length / 3).toBe(2 * 48 * 24);
  let tubeError = 0,
    normalError = 0;
  for (let o = 0; o < torus.positions.length; o += 3) {
    const x = torus.positions[o],
      y = torus.positions[o + 1],
      z = torus.positions[o + 2];
    // Distance from the core circle (radius R in the xy plane) is r everywhere.
    const ringDistance = Math.hypot(x, y) - R;
    tubeError = Math.max(tubeError, Math.abs(Math.hypot(ringDistance, z) - r));
    // The normal points from the core circle to the point.
    const coreX = (R * x) / Math.hypot(x, y),
      coreY = (R * y) / Math.hypot(x, y);
    normalError = Math.max(
      normalError,
      Math.abs(torus.normals[o] - (x - coreX) / r),
      Math.abs(torus.normals[o + 1] - (y - coreY) / r),
      Math.abs(torus.normals[o + 2] - z / r),
    );
  }
  expect(tubeError).toBeLessThan(1e-6);
  expect(normalError).toBeLessThan(1e-5);
  expect(weldVertices(torus.positions, torus.indices).positions.length).toBe(torus.positions.length);
  expect(isClosedManifold(torus)).toBe(true);
  expect(connectedVertexCount(torus)).toBe(torus.positions.length / 3);
  expect(outwardFraction(torus)).toBe(1);
  expect(() => createTorus(1, 1.2, 10, 10)).toThrow(RangeError);
  expect(() => createTorus(1, 0.3, 2, 10)).toThrow(RangeError);
});

/**
 * Mean curvature from the fundamental forms of p(u, v), by finite differences: an
 * estimate independent of the closed formula. Convex positive with the outward normal.
 */
function numericalTorusMeanCurvature(R: number, r: number, v: number): number {
  const point = (uu: number, vv: number) => [
    (R + r * Math.cos(vv)) * Math.cos(uu),
    (R + r * Math.cos(vv)) * Math.sin(uu),
    r * Math.sin(vv),
  ];
  const h = 1e-4,
    u = 0.3;
  const d = (f: (s: number) => number[], s: number) => f(s + h).map((value, i) => (value - f(s - h)[i]) / (2 * h));
  const pu = d((s) => point(s, v), u),
    pv = d((s) => point(u, s), v);
  const second = (f: (s: number) => number[], s: number) => f(s + h).map((value, i) => (value - 2 * f(s)[i] + f(s - h)[i]) / (h * h));
  const puu = second((s) => point(s, v), u),
    pvv = second((s) => point(u, s), v);
  const puv = d((s) => d((t) => point(t, s), u), v);
  const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = [pu[1] * pv[2] - pu[2] * pv[1], pu[2] * pv[0] - pu[0] * pv[2], pu[0] * pv[1] - pu[1] * pv[0]];
  const length = Math.hypot(cross[0], cross[1], cross[2]);
  const normal = cross.map((c) => c / length); // outward (checked by the orientation test)
  const E = dot(pu, pu),
    F = dot(pu, pv),
    G = dot(pv, pv);
  const L = dot(puu, normal),
    M = dot(puv, normal),
    N = dot(pvv, normal);
  return -(E * N - 2 * F * M + G * L) / (2 * (E * G - F * F));
}

test('torus mean curvature formula: matches the fundamental forms, outer convex, inner concave when r > R/2', () => {
  for (const [R, r] of [
    [1, 0.3],
    [1, 0.6],
    [2, 1.5],
  ]) {
    for (const v of [0, 0.7, Math.PI / 2, 2, Math.PI]) {
      expect(torusMeanCurvature(R, r, Math.cos(v))).toBeCloseTo(numericalTorusMeanCurvature(R, r, v), 3);
    }
    expect(torusMeanCurvature(R, r, 1)).toBeGreaterThan(0);
  }
  expect(torusMeanCurvature(1, 0.6, -1)).toBeLessThan(0);
  expect(torusMeanCurvature(2, 1.5, -1)).toBeLessThan(0);
  expect(torusMeanCurvature(1, 0.3, -1)).toBeGreaterThan(0);
  // At the top of the tube (v = π/2) only the tube curves: H = 1 / (2r).
  expect(torusMeanCurvature(1, 0.25, 0)).toBeCloseTo(2, 12);
});
