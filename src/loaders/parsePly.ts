/**
 * PLY after checks of our own (elements, properties, counts against the body's size). Binary
 * files are read by readBinaryPly straight into the mesh's typed arrays (a File's in pieces:
 * plyBinaryStream.ts); ASCII ones through three's PLYLoader (plyAscii.ts). See parseModel.ts.
 */
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { readPlyHeader, minimumBinarySize, type PlyElement, type PlyHeader } from './plyHeader.ts';
import { formatBytes, formatCount, triangleCountProblem } from './limits.ts';
import { PlyBodyTruncated, readBinaryPly, type BinaryPlyMesh } from './plyBinary.ts';
import { readBinaryPlyPieces } from './plyBinaryStream.ts';
import type { RawMesh } from './rawMesh.ts';

export async function parsePly(buffer: ArrayBuffer, bytes: Uint8Array, notes: string[]): Promise<RawMesh> {
  const header = readPlyHeader(bytes);
  const { declared, face } = checkPlyHeader(header, bytes.length - header.headerLength);
  if (header.format === 'ascii') {
    const needed = header.elements.reduce((sum, e) => sum + e.count, 0);
    const lines = countContentLines(bytes, header.headerLength);
    if (lines < needed) throw new ModelLoadProblem(`${declared}, but only ${formatCount(lines)} data lines follow: the file is truncated`);
    if (header.elements[header.elements.length - 1] === face && !lastFaceLineComplete(bytes, face.properties)) {
      throw new ModelLoadProblem(`${declared}, but the last face line is incomplete: the file is truncated`);
    }
    // three's reader (and three with it) loads only for ASCII files: a binary load's Worker stays small
    const { readAsciiPly } = await import('./plyAscii.ts');
    return meshOf(readAsciiPly(buffer, declared, header.elements.find((e) => e.name === 'vertex')!.count, face.count), face.count, notes);
  }
  return meshOf(
    readBody(() => readBinaryPly(bytes, header), declared),
    face.count,
    notes,
  );
}

/**
 * A PLY from a File whose first bytes (`head`) hold its header: a binary body of a layout
 * plyBinaryStream.ts reads is read in pieces, never whole; otherwise null, and the caller
 * reads the whole file for parsePly.
 */
export async function parsePlyPieces(blob: Blob, head: Uint8Array, notes: string[]): Promise<RawMesh | null> {
  const header = readPlyHeader(head);
  if (header.format === 'ascii') return null;
  const { declared, face } = checkPlyHeader(header, blob.size - header.headerLength);
  const body = await readBodyAsync(() => readBinaryPlyPieces(blob, header), declared);
  return body && meshOf(body, face.count, notes);
}

/** The checks a header allows before the body is read; `declared` opens the messages about the body. */
function checkPlyHeader(header: PlyHeader, bodyLength: number): { declared: string; face: PlyElement } {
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

  const declared = `its PLY header declares ${formatCount(vertex.count)} vertices and ${formatCount(face.count)} faces`;
  if (header.format !== 'ascii') {
    const needed = header.elements.reduce((sum, e) => sum + minimumBinarySize(e), 0);
    if (bodyLength < needed)
      throw new ModelLoadProblem(
        `${declared}, which need at least ${formatBytes(needed)} of data, but only ${formatBytes(bodyLength)} follow the header: the file is truncated`,
      );
  }
  return { declared, face };
}

function truncatedProblem(error: unknown, declared: string): unknown {
  if (!(error instanceof PlyBodyTruncated)) return error;
  return new ModelLoadProblem(`${declared}, but reading them failed (${error.message}): the file is truncated or corrupt`);
}

function readBody(read: () => BinaryPlyMesh, declared: string): BinaryPlyMesh {
  try {
    return read();
  } catch (error) {
    throw truncatedProblem(error, declared);
  }
}

async function readBodyAsync(read: () => Promise<BinaryPlyMesh | null>, declared: string): Promise<BinaryPlyMesh | null> {
  try {
    return await read();
  } catch (error) {
    throw truncatedProblem(error, declared);
  }
}

function meshOf({ positions, indices, skippedFaces }: BinaryPlyMesh, faceCount: number, notes: string[]): RawMesh {
  if (indices.length === 0)
    throw new ModelLoadProblem(
      `none of its ${formatCount(faceCount)} PLY faces is a triangle or a quad (faces with 3 or 4 corners are read)`,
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
