/** parseModel in Node: every format round-trips a known mesh, and every bad input gets its message. */
import { test, expect } from '@playwright/test';
import { parseModel } from '../../src/loaders/parseModel.ts';
import { detectFormat } from '../../src/loaders/detectFormat.ts';
import { ModelLoadProblem } from '../../src/loaders/ModelLoadProblem.ts';
import { fileSizeProblem, MAX_FILE_BYTES } from '../../src/loaders/limits.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { createSphere } from '../../src/geometry/analyticSurfaces.ts';
import {
  badInputCorpus, writeGlb, writeGltf, writeObj, writePlyAscii, writePlyBinary, writeStlAscii, writeStlBinary, TETRAHEDRON,
} from '../e2e/support/badInputCorpus.ts';

// three's FileLoader (used by GLTFLoader for data: URIs) reports progress with a DOM event Node lacks.
(globalThis as { ProgressEvent?: unknown }).ProgressEvent ??= class extends Event {
  constructor(type: string, readonly init: object = {}) {
    super(type);
    Object.assign(this, init);
  }
};

const encode = (s: string) => new TextEncoder().encode(s);
const bufferOf = (bytes: Uint8Array) => bytes.slice().buffer as ArrayBuffer;
const sphere = createSphere(1, 3); // 642 vertices, 1280 triangles

const formats: [string, Uint8Array][] = [
  ['sphere-ascii.ply', writePlyAscii(sphere)],
  ['sphere-le.ply', writePlyBinary(sphere, true)],
  ['sphere-be.ply', writePlyBinary(sphere, false)],
  ['sphere.obj', encode(writeObj(sphere, 3))],
  ['sphere-ascii.stl', encode(writeStlAscii(sphere))],
  ['sphere-binary.stl', writeStlBinary(sphere)],
  ['sphere.gltf', encode(writeGltf(sphere))],
  ['sphere.glb', writeGlb(sphere)],
];

for (const [name, bytes] of formats) {
  test(`round trip: ${name} welds back to 642 vertices and 1280 triangles`, async () => {
    const parsed = await parseModel(bufferOf(bytes), name);
    const welded = weldVertices(parsed.positions, parsed.indices);
    expect(welded.positions.length / 3).toBe(642);
    expect(welded.indices.length / 3).toBe(1280);
    expect(parsed.notes).toEqual([]);
  });
}

test('glTF nodes: each node transform is applied and the meshes are merged', async () => {
  const parsed = await parseModel(bufferOf(writeGlb(sphere, { translations: [[0, 0, 0], [5, 0, 0], [0, 0, -5]] })), 'three.glb');
  expect(parsed.meshCount).toBe(3);
  const welded = weldVertices(parsed.positions, parsed.indices);
  expect(welded.indices.length / 3).toBe(3 * 1280);
  let maxX = -Infinity, minZ = Infinity;
  for (let i = 0; i < parsed.positions.length; i += 3) {
    maxX = Math.max(maxX, parsed.positions[i]);
    minZ = Math.min(minZ, parsed.positions[i + 2]);
  }
  expect(maxX).toBeCloseTo(6, 5);
  expect(minZ).toBeCloseTo(-6, 5);
});

test('a wrong extension still loads, with a note', async () => {
  const parsed = await parseModel(bufferOf(writePlyBinary(TETRAHEDRON)), 'actually-ply.stl');
  expect(parsed.format).toBe('ply');
  expect(parsed.notes.join(' ')).toMatch(/ends in \.stl but the content is PLY/);
});

test('a binary STL whose header starts with "solid" is still read as binary', async () => {
  const bytes = writeStlBinary(TETRAHEDRON);
  bytes.set(encode('solid but binary'));
  expect(detectFormat(bytes, 'x.stl').format).toBe('stl-binary');
  expect((await parseModel(bufferOf(bytes), 'x.stl')).triangleCount).toBe(4);
});

test('the file size limit is refused with the limit named', () => {
  expect(fileSizeProblem(MAX_FILE_BYTES)).toBeNull();
  expect(fileSizeProblem(MAX_FILE_BYTES + 1)).toMatch(/above the limit of 256\.0 MB/);
});

const corpus = badInputCorpus();
test('the bad-input corpus has at least 30 cases with distinct names', () => {
  expect(corpus.length).toBeGreaterThanOrEqual(30);
  expect(new Set(corpus.map((c) => c.name)).size).toBe(corpus.length);
});

for (const bad of corpus) {
  test(`bad input: ${bad.what} (${bad.name})`, async () => {
    let problem: unknown = null;
    try {
      await parseModel(bufferOf(bad.bytes), bad.name);
    } catch (error) {
      problem = error;
    }
    expect(problem, 'parseModel must reject').toBeInstanceOf(ModelLoadProblem);
    expect((problem as Error).message).toMatch(bad.expected);
  });
}
