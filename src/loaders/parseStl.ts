/** STL, binary and ASCII, through three's STLLoader after checks of our own (see parseModel.ts). */
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { formatBytes, formatCount, triangleCountProblem } from './limits.ts';
import { toFloat32, type RawMesh } from './rawMesh.ts';

export function parseBinaryStl(buffer: ArrayBuffer, notes: string[]): RawMesh {
  if (buffer.byteLength < 84)
    throw new ModelLoadProblem(`it is only ${buffer.byteLength} bytes long, too short for a binary STL (84-byte header)`);
  const declared = new DataView(buffer).getUint32(80, true);
  const limit = triangleCountProblem(declared, 'its STL header declares');
  if (limit) throw new ModelLoadProblem(limit);
  if (declared === 0) throw new ModelLoadProblem('it has no faces: its binary STL header declares 0 triangles');
  const expected = 84 + 50 * declared;
  if (buffer.byteLength < expected) {
    throw new ModelLoadProblem(
      `its binary STL header declares ${formatCount(declared)} triangles, which need ${formatBytes(expected)}, but the file has only ${formatBytes(buffer.byteLength)}: it is truncated`,
    );
  }
  if (buffer.byteLength > expected)
    notes.push(`${formatCount(buffer.byteLength - expected)} bytes after the last STL triangle were ignored`);
  const exact = buffer.byteLength === expected ? buffer : buffer.slice(0, expected);
  const geometry = new STLLoader().parse(exact);
  return { positions: toFloat32(geometry.getAttribute('position').array), indices: null, meshCount: 1 };
}

export function parseAsciiStl(buffer: ArrayBuffer, bytes: Uint8Array): RawMesh {
  const text = new TextDecoder().decode(bytes);
  const facets = countMatches(text, /\bfacet\s+normal\b/g);
  const vertices = countMatches(text, /\bvertex\s/g);
  const limit = triangleCountProblem(facets, 'it declares');
  if (limit) throw new ModelLoadProblem(limit);
  if (facets === 0) throw new ModelLoadProblem('it has no faces: the ASCII STL contains no "facet normal" blocks');
  if (!/\bendsolid\b/.test(text))
    throw new ModelLoadProblem(`its ASCII STL has ${formatCount(facets)} facets but no closing "endsolid": the file is truncated`);
  if (vertices !== 3 * facets)
    throw new ModelLoadProblem(
      `its ASCII STL has ${formatCount(facets)} facets but ${formatCount(vertices)} vertices (each facet needs exactly 3): the file is malformed or truncated`,
    );
  const geometry = new STLLoader().parse(buffer);
  const position = geometry.getAttribute('position');
  if (!position || position.count !== vertices)
    throw new ModelLoadProblem(
      `its ASCII STL has ${formatCount(vertices)} vertex lines, but ${formatCount(position?.count ?? 0)} could be read: a solid block is not closed`,
    );
  return { positions: toFloat32(position.array), indices: null, meshCount: 1 };
}

function countMatches(text: string, pattern: RegExp): number {
  let count = 0;
  pattern.lastIndex = 0;
  while (pattern.exec(text) !== null) count++;
  return count;
}
