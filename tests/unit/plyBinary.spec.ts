/**
 * The big-mesh load path (issue 14): our binary PLY reader against three's PLYLoader on the
 * same mesh written as ASCII, a File read in pieces against the whole file, the layouts the fast path does not take, the welding shortcut
 * for an already welded mesh, and the crease choice's edge counts against the full survey.
 */
import { test, expect } from '@playwright/test';
import { parseModel } from '../../src/loaders/parseModel.ts';
import { readPlyHeader } from '../../src/loaders/plyHeader.ts';
import { readBinaryPlyPieces } from '../../src/loaders/plyBinaryStream.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { countEdgesAbove, surveyEdgeAngles } from '../../src/geometry/dihedralAngles.ts';
import { createBumpyShape } from '../../src/models/bumpyShape.ts';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { writePlyAscii, writePlyBinary } from '../e2e/support/badInputCorpus.ts';

const arrayBufferOf = (bytes: Uint8Array) => bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
const encode = (text: string) => new TextEncoder().encode(text);
/** A File's stand-in in Node. */
const fileOf = (bytes: Uint8Array) => new Blob([arrayBufferOf(bytes)]);
const concat = (...parts: Uint8Array[]) => {
  const out = new Uint8Array(parts.reduce((sum, p) => sum + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
};

test('a binary PLY (either byte order) reads to the same arrays as the same mesh in ASCII through PLYLoader', async () => {
  const torus = createTorus(1, 0.6, 40, 24);
  const ascii = await parseModel(arrayBufferOf(writePlyAscii(torus)), 'torus.ply');
  for (const littleEndian of [true, false]) {
    const binary = await parseModel(arrayBufferOf(writePlyBinary(torus, littleEndian)), 'torus.ply');
    expect(binary.vertexCount).toBe(40 * 24);
    expect(binary.triangleCount).toBe(2 * 40 * 24);
    expect(Array.from(binary.indices!)).toEqual(Array.from(ascii.indices!));
    // ASCII holds the decimal text of each float32, which reads back to the same float32.
    expect(Array.from(binary.positions)).toEqual(Array.from(ascii.positions));
    expect(binary.notes).toEqual([]);
  }
});

test('binary PLY with other vertex properties, a face property, quads, a pentagon and an extra element', async () => {
  // 4 vertices (x y z as double between a uchar and an int16 list), then an "edge" element, then faces
  // with a ushort list of int corners followed by a float: one triangle, one quad, one pentagon.
  const header = encode(
    [
      'ply',
      'format binary_big_endian 1.0',
      'element vertex 5',
      'property uchar red',
      'property double x',
      'property double y',
      'property double z',
      'property list uchar short tags',
      'element edge 1',
      'property int vertex1',
      'property int vertex2',
      'element face 3',
      'property list ushort int vertex_indices',
      'property float quality',
      'end_header',
      '',
    ].join('\n'),
  );
  const body = new DataView(new ArrayBuffer(1024));
  let o = 0;
  const corners = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0.5, 1.5, 0.25],
  ];
  corners.forEach(([x, y, z], v) => {
    body.setUint8(o++, 200);
    body.setFloat64(o, x);
    body.setFloat64((o += 8), y);
    body.setFloat64((o += 8), z);
    o += 8;
    body.setUint8(o++, v % 2); // 0 or 1 tags
    for (let k = 0; k < v % 2; k++, o += 2) body.setInt16(o, -7);
  });
  body.setInt32(o, 0);
  body.setInt32((o += 4), 1);
  o += 4;
  for (const face of [
    [0, 1, 2],
    [0, 1, 2, 3],
    [0, 1, 2, 3, 4],
  ]) {
    body.setUint16(o, face.length);
    o += 2;
    for (const v of face) {
      body.setInt32(o, v);
      o += 4;
    }
    body.setFloat32(o, 0.5);
    o += 4;
  }
  const parsed = await parseModel(arrayBufferOf(concat(header, new Uint8Array(body.buffer, 0, o))), 'mixed.ply');
  expect(Array.from(parsed.positions)).toEqual(corners.flat());
  // the quad split as PLYLoader splits it (0 1 2, 0 2 3); the pentagon skipped, with a note
  expect(Array.from(parsed.indices!)).toEqual([0, 1, 2, 0, 1, 2, 0, 2, 3]);
  expect(parsed.notes).toEqual(['1 PLY faces that are neither triangles nor quads were skipped']);
});

test('a binary PLY cut inside its faces is refused as truncated, naming what the header declares', async () => {
  const bytes = writePlyBinary(createTorus(1, 0.6, 10, 10));
  // The body has the size the header's minimum needs, so only the reader can see that the last
  // face, now claiming a fourth corner, runs past the end.
  const cut = bytes.slice();
  cut[cut.length - 13] = 4;
  await expect(parseModel(arrayBufferOf(cut), 'cut.ply')).rejects.toThrow(
    /100 vertices and 200 faces, but reading them failed .*truncated or corrupt/,
  );
});

/** A PLY of mixed faces (triangles, quads, a pentagon), a skipped "edge" element between, of float or double vertices. */
function mixedFacePly(littleEndian: boolean, double: boolean): Uint8Array {
  const torus = createTorus(1, 0.6, 12, 8);
  const vertexCount = torus.positions.length / 3;
  const header = encode(
    [
      'ply',
      `format binary_${littleEndian ? 'little' : 'big'}_endian 1.0`,
      `element vertex ${vertexCount}`,
      ...['x', 'y', 'z'].map((axis) => `property ${double ? 'double' : 'float'} ${axis}`),
      'property uchar red',
      'element edge 3',
      'property int vertex1',
      'property int vertex2',
      `element face ${torus.indices.length / 3 - 1}`,
      'property list uchar int vertex_indices',
      'end_header',
      '',
    ].join('\n'),
  );
  const body = new DataView(new ArrayBuffer(1 << 16));
  let o = 0;
  for (let v = 0; v < vertexCount; v++) {
    for (let k = 0; k < 3; k++) {
      if (double) body.setFloat64(o, torus.positions[3 * v + k], littleEndian);
      else body.setFloat32(o, torus.positions[3 * v + k], littleEndian);
      o += double ? 8 : 4;
    }
    body.setUint8(o++, v % 256);
  }
  o += 3 * 8;
  const triangles = torus.indices.length / 3;
  for (let t = 0; t < triangles - 1; t++) {
    // every fifth face a quad (a triangle and the next one's last corner), every seventh a pentagon
    const corners = Array.from(torus.indices.subarray(3 * t, 3 * t + 3));
    if (t % 5 === 0) corners.push(torus.indices[3 * t + 5]);
    if (t % 7 === 3) corners.push(torus.indices[3 * t + 4], torus.indices[3 * t + 5]);
    body.setUint8(o++, corners.length);
    for (const v of corners) {
      body.setInt32(o, v, littleEndian);
      o += 4;
    }
  }
  return concat(header, new Uint8Array(body.buffer, 0, o));
}

test('a File (Blob) of binary PLY read in pieces gives the arrays and notes of the whole file, whatever the piece size', async () => {
  for (const [littleEndian, double] of [
    [true, false],
    [false, true],
  ]) {
    const bytes = mixedFacePly(littleEndian, double);
    const whole = await parseModel(arrayBufferOf(bytes), 'mixed.ply');
    expect(whole.notes).toEqual([expect.stringMatching(/PLY faces that are neither triangles nor quads were skipped/)]);
    const fromFile = await parseModel(fileOf(bytes), 'mixed.ply');
    expect(Array.from(fromFile.positions)).toEqual(Array.from(whole.positions));
    expect(Array.from(fromFile.indices!)).toEqual(Array.from(whole.indices!));
    expect(fromFile.notes).toEqual(whole.notes);
    // Pieces that cut records everywhere: 29 to 64 bytes (a pentagon's record is 21 bytes, a vertex 13 or 25).
    const header = readPlyHeader(bytes);
    for (const pieceBytes of [29, 30, 31, 47, 64]) {
      const pieces = await readBinaryPlyPieces(fileOf(bytes), header, pieceBytes);
      expect(pieces, `piece of ${pieceBytes} bytes`).not.toBeNull();
      expect(Array.from(pieces!.positions)).toEqual(Array.from(whole.positions));
      expect(Array.from(pieces!.indices)).toEqual(Array.from(whole.indices!));
    }
  }
});

test('a File whose PLY layout the pieces cannot take (a list among the vertices) or in ASCII is read whole, to the same mesh', async () => {
  const torus = createTorus(1, 0.6, 10, 6);
  const ascii = writePlyAscii(torus);
  expect(await readBinaryPlyPieces(fileOf(ascii), readPlyHeader(ascii))).toBeNull();
  const fromFile = await parseModel(fileOf(ascii), 'torus.ply');
  expect(Array.from(fromFile.indices!)).toEqual(Array.from(torus.indices));
  const listAmongVertices = encode(
    'ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty list uchar int tags\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n',
  );
  expect(await readBinaryPlyPieces(fileOf(listAmongVertices), readPlyHeader(listAmongVertices))).toBeNull();
});

test('a File of binary PLY cut inside its faces, or shorter than its header needs, is refused as truncated, as the whole file is', async () => {
  const bytes = writePlyBinary(createTorus(1, 0.6, 10, 10));
  const lastFaceClaimsFour = bytes.slice();
  lastFaceClaimsFour[lastFaceClaimsFour.length - 13] = 4;
  await expect(parseModel(fileOf(lastFaceClaimsFour), 'cut.ply')).rejects.toThrow(
    /100 vertices and 200 faces, but reading them failed \(the data ends in face 199\).*truncated or corrupt/,
  );
  // fewer bytes than the header's minimum: refused before any piece is read
  await expect(parseModel(fileOf(bytes.subarray(0, bytes.length - 40)), 'short.ply')).rejects.toThrow(
    /need at least .* follow the header: the file is truncated/,
  );
});

test('welding an already welded mesh returns its own arrays, unchanged', () => {
  const torus = createTorus(1, 0.6, 30, 20);
  const positions = Float32Array.from(torus.positions);
  const indices = Uint32Array.from(torus.indices);
  const welded = weldVertices(positions, indices);
  expect(welded.positions).toBe(positions);
  expect(welded.indices).toBe(indices);
  // a copy of vertex 0 used by one more triangle: then it welds into new arrays
  const withCopy = Float32Array.from([...positions, ...positions.subarray(0, 3)]);
  const copyIndex = positions.length / 3;
  const welded2 = weldVertices(withCopy, Uint32Array.from([...indices, copyIndex, 1, 2]));
  expect(welded2.positions.length).toBe(positions.length);
  expect(welded2.positions).not.toBe(withCopy);
  expect(Array.from(welded2.indices.subarray(-3))).toEqual([0, 1, 2]);
});

test('the crease choice counts edges by cosine exactly as the full angle survey does', () => {
  for (const mesh of [createBumpyShape(4), createTorus(1, 0.6, 12, 6)]) {
    const { angles } = surveyEdgeAngles(mesh);
    for (const degrees of [10, 30, 60]) {
      const expected = { sharper: 0, band: 0 };
      for (const angle of angles) {
        if (angle > degrees) expected.sharper++;
        else if (angle > degrees / 2) expected.band++;
      }
      expect(countEdgesAbove(mesh, degrees, degrees / 2)).toEqual(expected);
      expect(expected.sharper + expected.band).toBeGreaterThan(0);
    }
  }
});

test('where a Blob stream has no BYOB reader, the chunks are copied in: the same bytes, in any buffer size', async () => {
  const bytes = mixedFacePly(true, false);
  const header = readPlyHeader(bytes);
  const whole = await readBinaryPlyPieces(fileOf(bytes), header);
  // a stand-in Blob whose stream is a plain (not byte) stream, in chunks of 7 bytes
  const plainStreamBlob = {
    size: bytes.length,
    slice: (from: number) => ({
      stream: () =>
        new ReadableStream<Uint8Array>({
          start(controller) {
            for (let o = from; o < bytes.length; o += 7) controller.enqueue(bytes.slice(o, Math.min(bytes.length, o + 7)));
            controller.close();
          },
        }),
    }),
  } as unknown as Blob;
  for (const pieceBytes of [29, 64, 4096]) {
    const copied = await readBinaryPlyPieces(plainStreamBlob, header, pieceBytes);
    expect(Array.from(copied!.positions), `buffer of ${pieceBytes}`).toEqual(Array.from(whole!.positions));
    expect(Array.from(copied!.indices), `buffer of ${pieceBytes}`).toEqual(Array.from(whole!.indices));
  }
});
