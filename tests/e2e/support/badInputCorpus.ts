/**
 * Model files made in the test, from a known mesh: writers for every supported format
 * (so each format can round-trip), and a corpus of bad inputs, each with the part of the
 * message the page must show. The writers and the corpus use no Node API (their bytes can
 * be built anywhere); the helpers at the end feed files to a Playwright page.
 */
import type { Page } from '@playwright/test';

export interface MeshData {
  positions: ArrayLike<number>;
  indices: ArrayLike<number>;
}

export interface ModelFile {
  name: string;
  bytes: Uint8Array;
}

export interface BadInput extends ModelFile {
  /** What is wrong, for the test's title. */
  what: string;
  /** A part of the message that must be shown. */
  expected: RegExp;
}

const encoder = new TextEncoder();
const text = (s: string) => encoder.encode(s);

function vertexCount(mesh: MeshData): number {
  return mesh.positions.length / 3;
}
function triangleCount(mesh: MeshData): number {
  return mesh.indices.length / 3;
}

// ------------------------------------------------------------------ writers

export function writePlyAscii(mesh: MeshData, options: { faceCount?: number; vertexCountHeader?: number } = {}): Uint8Array {
  const lines = [
    'ply',
    'format ascii 1.0',
    'comment written by the loading tests',
    `element vertex ${options.vertexCountHeader ?? vertexCount(mesh)}`,
    'property float x',
    'property float y',
    'property float z',
    `element face ${options.faceCount ?? triangleCount(mesh)}`,
    'property list uchar int vertex_indices',
    'end_header',
  ];
  for (let v = 0; v < vertexCount(mesh); v++)
    lines.push(`${mesh.positions[3 * v]} ${mesh.positions[3 * v + 1]} ${mesh.positions[3 * v + 2]}`);
  for (let t = 0; t < triangleCount(mesh); t++)
    lines.push(`3 ${mesh.indices[3 * t]} ${mesh.indices[3 * t + 1]} ${mesh.indices[3 * t + 2]}`);
  return text(lines.join('\n') + '\n');
}

export function writePlyBinary(
  mesh: MeshData,
  littleEndian = true,
  options: { vertexCountHeader?: number; faceCountHeader?: number } = {},
): Uint8Array {
  const header = text(
    [
      'ply',
      `format binary_${littleEndian ? 'little' : 'big'}_endian 1.0`,
      `element vertex ${options.vertexCountHeader ?? vertexCount(mesh)}`,
      'property float x',
      'property float y',
      'property float z',
      `element face ${options.faceCountHeader ?? triangleCount(mesh)}`,
      'property list uchar uint vertex_indices',
      'end_header',
      '',
    ].join('\n'),
  );
  const body = new DataView(new ArrayBuffer(vertexCount(mesh) * 12 + triangleCount(mesh) * 13));
  let o = 0;
  for (let i = 0; i < mesh.positions.length; i++, o += 4) body.setFloat32(o, mesh.positions[i], littleEndian);
  for (let t = 0; t < triangleCount(mesh); t++) {
    body.setUint8(o++, 3);
    for (let k = 0; k < 3; k++, o += 4) body.setUint32(o, mesh.indices[3 * t + k], littleEndian);
  }
  return concat(header, new Uint8Array(body.buffer));
}

export function writeObj(mesh: MeshData, objects = 1): string {
  const lines = ['# written by the loading tests'];
  for (let v = 0; v < vertexCount(mesh); v++)
    lines.push(`v ${mesh.positions[3 * v]} ${mesh.positions[3 * v + 1]} ${mesh.positions[3 * v + 2]}`);
  const perObject = Math.ceil(triangleCount(mesh) / objects);
  for (let t = 0; t < triangleCount(mesh); t++) {
    if (t % perObject === 0) lines.push(`o part${t / perObject}`);
    lines.push(`f ${mesh.indices[3 * t] + 1} ${mesh.indices[3 * t + 1] + 1} ${mesh.indices[3 * t + 2] + 1}`);
  }
  return lines.join('\n') + '\n';
}

export function writeStlAscii(mesh: MeshData): string {
  const lines = ['solid test'];
  for (let t = 0; t < triangleCount(mesh); t++) {
    lines.push('  facet normal 0 0 0', '    outer loop');
    for (let k = 0; k < 3; k++) {
      const v = mesh.indices[3 * t + k];
      lines.push(`      vertex ${mesh.positions[3 * v]} ${mesh.positions[3 * v + 1]} ${mesh.positions[3 * v + 2]}`);
    }
    lines.push('    endloop', '  endfacet');
  }
  lines.push('endsolid test');
  return lines.join('\n') + '\n';
}

export function writeStlBinary(mesh: MeshData, declaredTriangles = triangleCount(mesh)): Uint8Array {
  const view = new DataView(new ArrayBuffer(84 + 50 * triangleCount(mesh)));
  const title = text('binary STL written by the loading tests');
  new Uint8Array(view.buffer).set(title.subarray(0, 80));
  view.setUint32(80, declaredTriangles, true);
  let o = 84;
  for (let t = 0; t < triangleCount(mesh); t++) {
    o += 12; // normal left at 0
    for (let k = 0; k < 3; k++) {
      const v = mesh.indices[3 * t + k];
      for (let axis = 0; axis < 3; axis++, o += 4) view.setFloat32(o, mesh.positions[3 * v + axis], true);
    }
    o += 2;
  }
  return new Uint8Array(view.buffer);
}

export interface GltfOptions {
  /** One node per entry, each a translation of the same mesh. */
  translations?: [number, number, number][];
  mode?: number;
  version?: string;
  extensionsRequired?: string[];
  externalBuffer?: boolean;
}

/** A glTF document and its binary buffer (positions float32, indices uint32). */
function gltfParts(mesh: MeshData, options: GltfOptions): { json: Record<string, unknown>; bin: Uint8Array } {
  const positions = Float32Array.from(mesh.positions);
  const indices = Uint32Array.from(mesh.indices);
  const bin = concat(new Uint8Array(positions.buffer), new Uint8Array(indices.buffer));
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  const translations = options.translations ?? [[0, 0, 0]];
  const json: Record<string, unknown> = {
    asset: { version: options.version ?? '2.0', generator: 'loading tests' },
    scene: 0,
    scenes: [{ nodes: translations.map((_, i) => i) }],
    nodes: translations.map((translation) => ({ mesh: 0, translation })),
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, mode: options.mode ?? 4 }] }],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: positions.byteLength, target: 34962 },
      { buffer: 0, byteOffset: positions.byteLength, byteLength: indices.byteLength, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: positions.length / 3, type: 'VEC3', min, max },
      { bufferView: 1, componentType: 5125, count: indices.length, type: 'SCALAR' },
    ],
  };
  if (options.extensionsRequired) {
    json.extensionsUsed = options.extensionsRequired;
    json.extensionsRequired = options.extensionsRequired;
  }
  return { json, bin };
}

export function writeGltf(mesh: MeshData, options: GltfOptions = {}): string {
  const { json, bin } = gltfParts(mesh, options);
  (json.buffers as { uri?: string }[])[0].uri = options.externalBuffer
    ? 'mesh.bin'
    : `data:application/octet-stream;base64,${toBase64(bin)}`;
  return JSON.stringify(json);
}

export function writeGlb(mesh: MeshData, options: GltfOptions = {}): Uint8Array {
  const { json, bin } = gltfParts(mesh, options);
  return packGlb(json, bin);
}

/** A .gltf whose buffer is the separate file `binName` (returned with it). */
export function writeGltfWithBin(mesh: MeshData, binName: string): { gltf: string; bin: Uint8Array } {
  const { json, bin } = gltfParts(mesh, {});
  (json.buffers as { uri?: string }[])[0].uri = encodeURIComponent(binName);
  return { gltf: JSON.stringify(json), bin };
}

/** The GLB container: a JSON chunk and, when given, the BIN chunk (buffer 0). */
export function packGlb(json: object, bin: Uint8Array): Uint8Array {
  const jsonBytes = pad(text(JSON.stringify(json)), 0x20);
  const binBytes = pad(bin, 0);
  const out = new DataView(new ArrayBuffer(12 + 8 + jsonBytes.length + 8 + binBytes.length));
  out.setUint32(0, 0x46546c67, true); // glTF
  out.setUint32(4, 2, true);
  out.setUint32(8, out.byteLength, true);
  out.setUint32(12, jsonBytes.length, true);
  out.setUint32(16, 0x4e4f534a, true); // JSON
  new Uint8Array(out.buffer).set(jsonBytes, 20);
  out.setUint32(20 + jsonBytes.length, binBytes.length, true);
  out.setUint32(24 + jsonBytes.length, 0x004e4942, true); // BIN
  new Uint8Array(out.buffer).set(binBytes, 28 + jsonBytes.length);
  return new Uint8Array(out.buffer);
}

function pad(bytes: Uint8Array, fill: number): Uint8Array {
  const padded = new Uint8Array(Math.ceil(bytes.length / 4) * 4).fill(fill);
  padded.set(bytes);
  return padded;
}

export function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

export function toBase64(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary);
}

// ------------------------------------------------------------------ bad inputs

/** Deterministic pseudo-random bytes (xorshift32). */
export function randomBytes(length: number, seed: number): Uint8Array {
  const out = new Uint8Array(length);
  let state = seed >>> 0 || 1;
  for (let i = 0; i < length; i++) {
    state ^= state << 13;
    state ^= state >>> 17;
    state ^= state << 5;
    out[i] = state & 0xff;
  }
  return out;
}

/** A small closed mesh: a tetrahedron. */
export const TETRAHEDRON: MeshData = {
  positions: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1],
  indices: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
};

function withPositions(mesh: MeshData, change: (positions: number[]) => void): MeshData {
  const positions = Array.from(mesh.positions);
  change(positions);
  return { positions, indices: mesh.indices };
}

function withIndices(mesh: MeshData, change: (indices: number[]) => void): MeshData {
  const indices = Array.from(mesh.indices);
  change(indices);
  return { positions: mesh.positions, indices };
}

const plyHeader = (lines: string[]) => ['ply', 'format ascii 1.0', ...lines, 'end_header'].join('\n') + '\n';

/** At least 30 bad files, each with the message part that must be shown. */
export function badInputCorpus(): BadInput[] {
  const tet = TETRAHEDRON;
  const nan = withPositions(tet, (p) => (p[4] = NaN));
  const inf = withPositions(tet, (p) => (p[6] = Infinity));
  const outOfRange = withIndices(tet, (i) => (i[5] = 99));
  const degenerate: MeshData = { positions: tet.positions, indices: [0, 0, 1, 1, 2, 2, 3, 3, 3] };
  const collinear: MeshData = { positions: [0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0], indices: [0, 1, 2, 1, 2, 3] };
  const plyBinary = writePlyBinary(tet);
  const glb = writeGlb(tet);
  const stlAscii = writeStlAscii(tet);
  const cases: BadInput[] = [
    { what: 'an empty PLY file', name: 'empty.ply', bytes: new Uint8Array(0), expected: /empty/ },
    { what: 'an empty OBJ file', name: 'empty.obj', bytes: new Uint8Array(0), expected: /empty/ },
    {
      what: 'random bytes without extension',
      name: 'noise',
      bytes: randomBytes(4096, 1),
      expected: /not a PLY, OBJ, STL, glTF or GLB model/,
    },
    { what: 'random bytes named .ply', name: 'noise.ply', bytes: randomBytes(4096, 2), expected: /name ends in \.ply/ },
    { what: 'random bytes named .obj', name: 'noise.obj', bytes: randomBytes(2000, 3), expected: /name ends in \.obj/ },
    { what: 'random bytes named .stl', name: 'noise.stl', bytes: randomBytes(3000, 4), expected: /STL header declares/ },
    { what: 'random bytes after a GLB magic', name: 'noise.glb', bytes: concat(text('glTF'), randomBytes(500, 5)), expected: /GLB/ },
    {
      what: 'plain text named .stl',
      name: 'readme.stl',
      bytes: text('This is not a model at all.\nJust text.\n'),
      expected: /not a PLY, OBJ, STL, glTF or GLB model/,
    },
    {
      what: 'a binary PLY cut in half',
      name: 'truncated-binary.ply',
      bytes: plyBinary.subarray(0, Math.floor(plyBinary.length * 0.6)),
      expected: /truncated/,
    },
    { what: 'an ASCII PLY cut in half', name: 'truncated-ascii.ply', bytes: writePlyAscii(tet).subarray(0, 240), expected: /truncated/ },
    {
      what: 'a PLY header without end_header',
      name: 'no-end-header.ply',
      bytes: text('ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n'),
      expected: /end_header/,
    },
    {
      what: 'a PLY header with more vertices than the data',
      name: 'too-many-vertices.ply',
      bytes: writePlyBinary(tet, true, { vertexCountHeader: 5000 }),
      expected: /5,000 vertices.*truncated/,
    },
    {
      what: 'an ASCII PLY header with more faces than the data',
      name: 'too-many-faces.ply',
      bytes: writePlyAscii(tet, { faceCount: 40 }),
      expected: /40 faces.*truncated/,
    },
    {
      what: 'a NaN coordinate in an ASCII PLY',
      name: 'nan.ply',
      bytes: writePlyAscii(nan),
      expected: /vertex 2 has a coordinate that is NaN/,
    },
    {
      what: 'an Infinity coordinate in a big-endian binary PLY',
      name: 'inf.ply',
      bytes: writePlyBinary(inf, false),
      expected: /vertex 3 has a coordinate that is Infinity/,
    },
    {
      what: 'a face index out of range in a PLY',
      name: 'bad-index.ply',
      bytes: writePlyBinary(outOfRange),
      expected: /face 2 refers to vertex 100, but there are only 4 vertices/,
    },
    {
      what: 'a PLY with zero faces',
      name: 'zero-faces.ply',
      bytes: writePlyAscii({ positions: tet.positions, indices: [] }),
      expected: /declares 0 faces/,
    },
    {
      what: 'a PLY point cloud',
      name: 'points.ply',
      bytes: text(plyHeader(['element vertex 3', 'property float x', 'property float y', 'property float z']) + '0 0 0\n1 0 0\n0 1 0\n'),
      expected: /point cloud/,
    },
    {
      what: 'a PLY of triangle strips',
      name: 'strips.ply',
      bytes: text(
        plyHeader([
          'element vertex 4',
          'property float x',
          'property float y',
          'property float z',
          'element tristrips 1',
          'property list int int vertex_indices',
        ]) + '0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 2 3\n',
      ),
      expected: /triangle strips/,
    },
    { what: 'a PLY with only degenerate faces', name: 'degenerate.ply', bytes: writePlyAscii(degenerate), expected: /degenerate/ },
    {
      what: 'a PLY with only pentagons',
      name: 'pentagons.ply',
      bytes: text(
        plyHeader([
          'element vertex 5',
          'property float x',
          'property float y',
          'property float z',
          'element face 1',
          'property list uchar int vertex_indices',
        ]) + '0 0 0\n1 0 0\n1 1 0\n0.5 1.5 0\n0 1 0\n5 0 1 2 3 4\n',
      ),
      expected: /triangle or a quad/,
    },
    {
      what: 'a PLY in an unknown format',
      name: 'middle-endian.ply',
      bytes: text('ply\nformat binary_middle_endian 1.0\nelement vertex 0\nend_header\n'),
      expected: /binary_middle_endian/,
    },
    {
      what: 'a PLY declaring more faces than the limit',
      name: 'huge.ply',
      bytes: text(
        plyHeader([
          'element vertex 3',
          'property float x',
          'property float y',
          'property float z',
          'element face 10000000',
          'property list uchar int vertex_indices',
        ]),
      ),
      expected: /10,000,000 triangles, above the limit of 4,000,000/,
    },
    {
      what: 'a binary STL cut short',
      name: 'truncated.stl',
      bytes: writeStlBinary(tet).subarray(0, 150),
      expected: /declares 4 triangles.*truncated/,
    },
    {
      what: 'a binary STL declaring more triangles than the limit',
      name: 'huge.stl',
      bytes: writeStlBinary({ positions: [], indices: [] }, 5_000_000),
      expected: /5,000,000 triangles, above the limit of 4,000,000/,
    },
    {
      what: 'a binary STL with zero triangles',
      name: 'zero.stl',
      bytes: writeStlBinary({ positions: [], indices: [] }),
      expected: /declares 0 triangles/,
    },
    { what: 'a binary STL with a NaN coordinate', name: 'nan.stl', bytes: writeStlBinary(nan), expected: /not a finite number/ },
    {
      what: 'a binary STL with only zero-area faces',
      name: 'flat.stl',
      bytes: writeStlBinary(collinear),
      expected: /degenerate \(zero area\)/,
    },
    { what: 'a binary STL of 40 bytes', name: 'tiny.stl', bytes: randomBytes(40, 7), expected: /too short/ },
    {
      what: 'an ASCII STL without endsolid',
      name: 'truncated-ascii.stl',
      bytes: text(stlAscii.slice(0, stlAscii.indexOf('endsolid'))),
      expected: /endsolid/,
    },
    {
      what: 'an ASCII STL facet with two vertices',
      name: 'two-vertices.stl',
      bytes: text('solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid t\n'),
      expected: /exactly 3/,
    },
    {
      what: 'an ASCII STL without facets',
      name: 'no-facets.stl',
      bytes: text('solid empty\nendsolid empty\n'),
      expected: /no "facet normal"/,
    },
    {
      what: 'an OBJ with a NaN coordinate',
      name: 'nan.obj',
      bytes: text(writeObj(tet).replace('v 1 0 0', 'v nan 0 0')),
      expected: /line 3: bad vertex coordinate "nan"/,
    },
    {
      what: 'an OBJ with a face index out of range',
      name: 'bad-index.obj',
      bytes: text(writeObj(tet).replace('f 1 3 2', 'f 1 3 9')),
      expected: /face index 9 out of range/,
    },
    {
      what: 'an OBJ cut inside a face line',
      name: 'truncated.obj',
      bytes: text('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2'),
      expected: /line 6: face needs at least 3 vertices/,
    },
    { what: 'an OBJ with vertices and no faces', name: 'no-faces.obj', bytes: text('v 0 0 0\nv 1 0 0\nv 0 1 0\n'), expected: /no faces/ },
    { what: 'an OBJ with lines only', name: 'lines.obj', bytes: text('v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n'), expected: /line object/ },
    { what: 'an OBJ with points only', name: 'points.obj', bytes: text('v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n'), expected: /point object/ },
    {
      what: 'an OBJ with only degenerate faces',
      name: 'degenerate.obj',
      bytes: text('v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n'),
      expected: /degenerate/,
    },
    { what: 'a glTF cut short', name: 'truncated.gltf', bytes: text(writeGltf(tet).slice(0, 200)), expected: /not valid JSON/ },
    {
      what: 'a glTF whose .bin was not given with it',
      name: 'external.gltf',
      bytes: text(writeGltf(tet, { externalBuffer: true })),
      expected: /separate file "mesh\.bin", which was not given with it: drop "external\.gltf" together with that file/,
    },
    { what: 'a glTF of points', name: 'points.gltf', bytes: text(writeGltf(tet, { mode: 0 })), expected: /points only/ },
    { what: 'a GLB of line strips', name: 'lines.glb', bytes: writeGlb(tet, { mode: 3 }), expected: /line strips only/ },
    { what: 'a GLB cut short', name: 'truncated.glb', bytes: glb.subarray(0, glb.length - 30), expected: /truncated/ },
    { what: 'a glTF 1.0 file', name: 'old.gltf', bytes: text(writeGltf(tet, { version: '1.0' })), expected: /not glTF 2\.0/ },
    { what: 'a GLB with a NaN coordinate', name: 'nan.glb', bytes: writeGlb(nan), expected: /not a finite number/ },
    { what: 'a GLB with an index out of range', name: 'bad-index.glb', bytes: writeGlb(outOfRange), expected: /refers to vertex 100/ },
    {
      what: 'a glTF requiring an unknown extension',
      name: 'unknown-extension.gltf',
      bytes: text(writeGltf(tet, { extensionsRequired: ['EXT_imaginary'] })),
      expected: /requires the glTF extension EXT_imaginary/,
    },
  ];
  return cases;
}

// ------------------------------------------------------------------ feeding files to the page

/** Finished loads so far (ModelInput counts them in data-loads). */
export async function finishedLoads(page: Page): Promise<number> {
  return Number(await page.locator('.model-status').getAttribute('data-loads'));
}

async function waitForLoads(page: Page, count: number): Promise<void> {
  await page.waitForFunction((n) => Number((document.querySelector('.model-status') as HTMLElement | null)?.dataset.loads) >= n, count, {
    timeout: 110_000,
  });
  await page.evaluate(() => window.shading.ready());
}

/** Chooses a file with the panel's file input; resolves when the load finished (or failed). */
export async function chooseFile(page: Page, file: ModelFile, wait = true): Promise<void> {
  await chooseFiles(page, [file], wait);
}

/** Chooses several files at once in the file input (it is `multiple`), as a user selecting them. */
export async function chooseFiles(page: Page, files: ModelFile[], wait = true): Promise<void> {
  const before = await finishedLoads(page);
  await page.setInputFiles(
    'input.model-file-input',
    files.map((file) => ({ name: file.name, mimeType: 'application/octet-stream', buffer: Buffer.from(file.bytes) })),
  );
  if (wait) await waitForLoads(page, before + 1);
}

/** Drops a file on the canvas, with a DataTransfer built in the page as a browser would. */
export async function dropFile(page: Page, file: ModelFile, wait = true): Promise<void> {
  await dropFiles(page, [file], wait);
}

/** Drops several files at once (one DataTransfer holding all of them). */
export async function dropFiles(page: Page, files: ModelFile[], wait = true): Promise<void> {
  const before = await finishedLoads(page);
  await page.evaluate(
    (list) => {
      const transfer = new DataTransfer();
      for (const { name, base64 } of list) transfer.items.add(new File([Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))], name));
      const target = document.getElementById('viewport')!;
      for (const type of ['dragenter', 'dragover', 'drop']) {
        target.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: transfer }));
      }
    },
    files.map((file) => ({ name: file.name, base64: toBase64(file.bytes) })),
  );
  if (wait) await waitForLoads(page, before + 1);
}

export async function waitForNextLoad(page: Page, before: number): Promise<void> {
  await waitForLoads(page, before + 1);
}

/** Texts of the messages the page shows (StatusOverlay), oldest first. */
export async function shownMessages(page: Page): Promise<string[]> {
  return page.locator('.status-message').allTextContents();
}

/** Share of pixels covered by the model in a small float read-back of the current view. */
export async function modelCoverage(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const image = await window.shading.measure('color', 80, 60);
    let covered = 0;
    for (let i = 3; i < image.data.length; i += 4) if (image.data[i] > 0.5) covered++;
    return covered / (image.width * image.height);
  });
}
