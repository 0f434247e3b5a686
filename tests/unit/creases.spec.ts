/**
 * Crease angle: dihedral angles, the fan split, the 'auto' choice, and what prepareMesh
 * makes of a cube, a smooth sphere, fandisk and the scans.
 */

import { test, expect } from '@playwright/test';
import { prepareMesh, type PreparedMesh } from '../../src/geometry/prepareMesh.ts';
import { surveyEdgeAngles } from '../../src/geometry/dihedralAngles.ts';
import { splitCreases } from '../../src/geometry/splitCreases.ts';
import { chooseCreaseAngle, type CreaseSetting } from '../../src/geometry/creaseChoice.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { createSphere } from '../../src/models/analyticSurfaces.ts';
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { loadObj, missingModelMessage, modelPath, toTriangleSoup } from './support.ts';

const DEFAULT_CREASES: CreaseSetting = { mode: DEFAULT_SETTINGS.creases, angleDegrees: DEFAULT_SETTINGS.creaseAngle };
const AT_60: CreaseSetting = { mode: 'on', angleDegrees: 60 };
const OFF: CreaseSetting = { mode: 'off', angleDegrees: 60 };

/** The unit cube [0, 1]^3, 8 shared corners, 12 outward triangles. */
function cube(): IndexedMesh {
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]);
  const indices = new Uint32Array([
    0,
    2,
    1,
    0,
    3,
    2, // z = 0
    4,
    5,
    6,
    4,
    6,
    7, // z = 1
    0,
    1,
    5,
    0,
    5,
    4, // y = 0
    3,
    7,
    6,
    3,
    6,
    2, // y = 1
    0,
    4,
    7,
    0,
    7,
    3, // x = 0
    1,
    2,
    6,
    1,
    6,
    5, // x = 1
  ]);
  return { positions, indices };
}

/** The outward normal of the cube face a vertex's triangles lie on, checked per triangle corner. */
function expectFlatCubeNormals(prepared: PreparedMesh, normals: Float32Array): void {
  const { positions, indices } = prepared;
  for (let t = 0; t < indices.length; t += 3) {
    const corners = [indices[t], indices[t + 1], indices[t + 2]];
    // The axis on which the three corners agree is the face's; the face is at 0 or 1 on it.
    const axis = [0, 1, 2].find((a) => corners.every((c) => positions[c * 3 + a] === positions[corners[0] * 3 + a]))!;
    const expected = [0, 0, 0];
    expected[axis] = positions[corners[0] * 3 + axis] === 1 ? 1 : -1;
    for (const c of corners) {
      expect([normals[c * 3], normals[c * 3 + 1], normals[c * 3 + 2]].map((x) => Math.round(x * 1e5) / 1e5)).toEqual(expected);
    }
  }
}

test('dihedral angles: the edges of a cube are 90 degrees, its face diagonals 0; a flipped triangle does not change the angle', () => {
  const survey = surveyEdgeAngles(cube());
  expect(survey.angles.length).toBe(18);
  expect(survey.boundaryEdges).toBe(0);
  expect(survey.nonManifoldEdges).toBe(0);
  const sorted = [...survey.angles].sort((a, b) => a - b);
  for (const angle of sorted.slice(0, 6)) expect(angle).toBeCloseTo(0, 6);
  for (const angle of sorted.slice(6)) expect(angle).toBeCloseTo(90, 6);

  const flipped = cube();
  [flipped.indices[1], flipped.indices[2]] = [flipped.indices[2], flipped.indices[1]];
  const flippedSorted = [...surveyEdgeAngles(flipped).angles].sort((a, b) => a - b);
  for (let i = 0; i < sorted.length; i++) expect(flippedSorted[i]).toBeCloseTo(sorted[i], 6);
});

test('a cube with crease angle 60 gets 24 vertices (4 per face) and flat normals n and n_s', () => {
  for (const source of [cube(), { positions: toTriangleSoup(cube()), indices: null }]) {
    const prepared = prepareMesh(source.positions, source.indices, { sigma: 2, detailSigma: 0 }, undefined, AT_60);
    expect(prepared.vertexCount).toBe(24);
    expect(prepared.triangleCount).toBe(12);
    expect(prepared.creaseAngle).toBe(60);
    expect(prepared.creaseEdgeCount).toBe(12);
    expectFlatCubeNormals(prepared, prepared.shadingNormals);
    expectFlatCubeNormals(prepared, prepared.smoothedNormals);
  }
});

test("a cube with creases off keeps 8 vertices and averaged normals (1, 1, 1)/sqrt 3 at the corners; 'auto' splits it like 'on'", () => {
  const prepared = prepareMesh(cube().positions, cube().indices, { sigma: 2, detailSigma: 0 }, undefined, OFF);
  expect(prepared.vertexCount).toBe(8);
  expect(prepared.creaseAngle).toBe(0);
  expect(prepared.creaseEdgeCount).toBe(0);
  for (let v = 0; v < 8; v++) {
    for (let axis = 0; axis < 3; axis++) {
      const outward = prepared.positions[v * 3 + axis] === 1 ? 1 : -1;
      expect(prepared.shadingNormals[v * 3 + axis]).toBeCloseTo(outward / Math.sqrt(3), 5);
    }
  }
  // Every one of a cube's sharp edges stands apart from its flat diagonals.
  const auto = prepareMesh(cube().positions, cube().indices, { sigma: 2, detailSigma: 0 }, undefined, { mode: 'auto', angleDegrees: 60 });
  expect(auto.vertexCount).toBe(24);
  // Above the cube's 90 degrees nothing is a crease.
  expect(
    prepareMesh(cube().positions, cube().indices, { sigma: 2, detailSigma: 0 }, undefined, { mode: 'on', angleDegrees: 95 }).vertexCount,
  ).toBe(8);
});

test('a smooth sphere is untouched by creases: same vertices, indices and normals as without', () => {
  const sphere = createSphere(1, 4);
  const without = prepareMesh(sphere.positions, sphere.indices, { sigma: 2, detailSigma: 0 }, undefined, OFF);
  for (const creases of [AT_60, DEFAULT_CREASES, { mode: 'on', angleDegrees: 10 } as CreaseSetting]) {
    const withCreases = prepareMesh(sphere.positions, sphere.indices, { sigma: 2, detailSigma: 0 }, undefined, creases);
    expect(withCreases.vertexCount).toBe(without.vertexCount);
    expect(withCreases.creaseEdgeCount).toBe(0);
    expect(withCreases.indices).toEqual(without.indices);
    expect(withCreases.shadingNormals).toEqual(without.shadingNormals);
    expect(withCreases.smoothedNormals).toEqual(without.smoothedNormals);
  }
});

test('the split mesh welds back to the unsplit one (how the Worker prepares the shown mesh again at another crease angle)', () => {
  const creased = prepareMesh(cube().positions, cube().indices, { sigma: 2, detailSigma: 0 }, undefined, AT_60);
  const again = prepareMesh(creased.positions, creased.indices, { sigma: 2, detailSigma: 0 }, undefined, OFF);
  const direct = prepareMesh(cube().positions, cube().indices, { sigma: 2, detailSigma: 0 }, undefined, OFF);
  expect(again.vertexCount).toBe(8);
  expect(again.positions).toEqual(direct.positions);
  expect(again.indices).toEqual(direct.indices);
  expect(again.shadingNormals).toEqual(direct.shadingNormals);
});

test('a crease that ends inside a smooth region does not split its end vertex', () => {
  // A sheet folded by 90 degrees along x = 0 for y in [-1, 0] and flat beyond: a dart.
  // Vertices: a 3 x 3 grid in (x, y), z = -|x| for y <= 0 (the fold) and 0 for y = 1.
  const positions: number[] = [];
  for (const y of [-1, 0, 1]) for (const x of [-1, 0, 1]) positions.push(x, y, y < 1 ? -Math.abs(x) : 0);
  const indices: number[] = [];
  for (let row = 0; row < 2; row++) {
    for (let column = 0; column < 2; column++) {
      const a = row * 3 + column;
      indices.push(a, a + 1, a + 4, a, a + 4, a + 3);
    }
  }
  const mesh = { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
  const split = splitCreases(mesh, 70); // the fold is 90 degrees; the twisted quads beyond it reach 60
  // Only the edge (0, -1)-(0, 0) is a crease; its end (0, 0) has one fan, its start (0, -1) is on the border, two fans.
  expect(split.creaseEdgeCount).toBe(1);
  expect(split.mesh.positions.length / 3).toBe(10);
  expect([...split.sourceVertex].filter((v) => v === 1)).toHaveLength(2);
  expect([...split.sourceVertex].filter((v) => v === 4)).toHaveLength(1);
});

test("fandisk at the default crease setting ('auto', 60 degrees): its 700 crease edges are split, 710 vertex copies", () => {
  const path = modelPath('fandisk.obj');
  test.skip(path === null, missingModelMessage('fandisk.obj'));
  const raw = loadObj(path!);
  const welded = weldVertices(raw.positions, raw.indices);
  expect(welded.positions.length / 3).toBe(6475);
  const prepared = prepareMesh(raw.positions, raw.indices, { sigma: 2, detailSigma: 0 }, undefined, DEFAULT_CREASES);
  expect(prepared.creaseAngle).toBe(60);
  expect(prepared.creaseEdgeCount).toBe(700);
  expect(prepared.vertexCount).toBe(6475 + 710);
  expect(prepared.triangleCount).toBe(12946);
  const off = prepareMesh(raw.positions, raw.indices, { sigma: 2, detailSigma: 0 }, undefined, OFF);
  expect(off.vertexCount).toBe(6475);
});

for (const file of ['stanford-bunny.obj', 'armadillo.obj', 'dragon.obj']) {
  test(`${file} is not split at the default crease setting, though it has edges sharper than 60 degrees`, () => {
    const path = modelPath(file);
    test.skip(path === null, missingModelMessage(file));
    const raw = loadObj(path!);
    const welded = weldVertices(raw.positions, raw.indices);
    const decision = chooseCreaseAngle(welded, DEFAULT_CREASES);
    expect(decision.sharperEdges).toBeGreaterThan(50); // 'on' would cut it
    expect(decision.angleDegrees).toBe(0);
    const prepared = prepareMesh(raw.positions, raw.indices, { sigma: 0, detailSigma: 0 }, undefined, DEFAULT_CREASES);
    expect(prepared.vertexCount).toBe(welded.positions.length / 3);
    expect(prepared.creaseEdgeCount).toBe(0);
  });
}

test('a crease angle that is not a finite number >= 0 is refused', () => {
  expect(() => splitCreases(cube(), NaN)).toThrow(/crease angle/);
  expect(() => splitCreases(cube(), -1)).toThrow(/crease angle/);
});
