/**
 * PLY after checks of our own (elements, properties, counts against the body's size). Binary
 * files are read by readBinaryPly straight into the mesh's typed arrays; ASCII ones through
 * three's PLYLoader (plyAscii.ts). See parseModel.ts.
 */
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { readPlyHeader, minimumBinarySize } from './plyHeader.ts';
import { formatBytes, formatCount, triangleCountProblem } from './limits.ts';
import { PlyBodyTruncated, readBinaryPly } from './plyBinary.ts';
import type { RawMesh } from './rawMesh.ts';

export async function parsePly(buffer: ArrayBuffer, bytes: Uint8Array, notes: string[]): Promise<RawMesh> {
  const header = readPlyHeader(bytes);
  const vertex = header.elements.find((e) => e.name === 'vertex');
  const face = header.elements.find((e) => e.name === 'face');
  if (!vertex) throw new ModelLoadProblem('its PLY header declares no "vertex" element');
  for (const axis of ['x', 'y', 'z']) {
    if (!vertex.properties.some((p) => p.name === axis && p.type !== 'list'))
      throw new ModelLoadProblem(`its PLY vertices have no "${axis}" property`);
  }
  if (!face) {
    const strips = header.elements.find((e) => /strip/i.test(e.name));
    if (strips)
      throw new ModelLoadProblem(
        `it stores triangle strips (PLY element "${strips.name}"), which are not supported; export faces ("element face") instead`,
      );
    const others = header.elements.filter((e) => e !== vertex).map((e) => `"${e.name}"`);
    throw new ModelLoadProblem(
      `it has no faces: its PLY header declares ${formatCount(vertex.count)} vertices and no "face" element${others.length ? ` (only ${others.join(', ')})` : ''}, so it is a point cloud or edge set, which cannot be shaded`,
    );
  }
  if (!face.properties.some((p) => p.type === 'list' && (p.name === 'vertex_indices' || p.name === 'vertex_index'))) {
    throw new ModelLoadProblem('its PLY faces have no "vertex_indices" list');
  }
  if (face.count === 0) throw new ModelLoadProblem('it has no faces: its PLY header declares 0 faces');
  const limit = triangleCountProblem(face.count, 'its PLY header declares at least');
  if (limit) throw new ModelLoadProblem(limit);
  if (vertex.count === 0) throw new ModelLoadProblem('it has no vertices: its PLY header declares 0 vertices');

  const body = bytes.length - header.headerLength;
  const declared = `its PLY header declares ${formatCount(vertex.count)} vertices and ${formatCount(face.count)} faces`;
  if (header.format === 'ascii') {
    const needed = header.elements.reduce((sum, e) => sum + e.count, 0);
    const lines = countContentLines(bytes, header.headerLength);
    if (lines < needed) throw new ModelLoadProblem(`${declared}, but only ${formatCount(lines)} data lines follow: the file is truncated`);
    if (header.elements[header.elements.length - 1] === face && !lastFaceLineComplete(bytes, face.properties)) {
      throw new ModelLoadProblem(`${declared}, but the last face line is incomplete: the file is truncated`);
    }
  } else {
    const needed = header.elements.reduce((sum, e) => sum + minimumBinarySize(e), 0);
    if (body < needed)
      throw new ModelLoadProblem(
        `${declared}, which need at least ${formatBytes(needed)} of data, but only ${formatBytes(body)} follow the header: the file is truncated`,
      );
  }

  let positions: Float32Array;
  let indices: Uint32Array;
  let skippedFaces: number;
  if (header.format === 'ascii') {
    // three's reader (and three with it) loads only for ASCII files: a binary load's Worker stays small
    const { readAsciiPly } = await import('./plyAscii.ts');
    ({ positions, indices, skippedFaces } = readAsciiPly(buffer, declared, vertex.count, face.count));
  } else {
    try {
      ({ positions, indices, skippedFaces } = readBinaryPly(bytes, header));
    } catch (error) {
      if (!(error instanceof PlyBodyTruncated)) throw error;
      throw new ModelLoadProblem(`${declared}, but reading them failed (${error.message}): the file is truncated or corrupt`);
    }
  }
  if (indices.length === 0)
    throw new ModelLoadProblem(
      `none of its ${formatCount(face.count)} PLY faces is a triangle or a quad (faces with 3 or 4 corners are read)`,
    );
  if (skippedFaces > 0) notes.push(`${formatCount(skippedFaces)} PLY faces that are neither triangles nor quads were skipped`);
  return { positions, indices, meshCount: 1 };
}

/** Whether the last line of an ASCII PLY whose last element is `face` has all its values. */
function lastFaceLineComplete(bytes: Uint8Array, properties: { type: string }[]): boolean {
  let end = bytes.length;
  while (end > 0 && (bytes[end - 1] === 10 || bytes[end - 1] === 13 || bytes[end - 1] === 32 || bytes[end - 1] === 9)) end--;
  let start = end;
  while (start > 0 && bytes[start - 1] !== 10 && bytes[start - 1] !== 13) start--;
  const tokens = new TextDecoder().decode(bytes.subarray(start, end)).trim().split(/\s+/);
  let needed = 0;
  for (const property of properties) {
    if (property.type === 'list') {
      const count = Number(tokens[needed]);
      if (!Number.isInteger(count) || count < 0) return false;
      needed += 1 + count;
    } else {
      needed += 1;
    }
  }
  return tokens.length >= needed;
}

/** Lines with something other than whitespace, from `start`. */
function countContentLines(bytes: Uint8Array, start: number): number {
  let lines = 0;
  let content = false;
  for (let i = start; i < bytes.length; i++) {
    const b = bytes[i];
    if (b === 10 || b === 13) {
      if (content) lines++;
      content = false;
    } else if (b !== 32 && b !== 9) {
      content = true;
    }
  }
  return content ? lines + 1 : lines;
}
