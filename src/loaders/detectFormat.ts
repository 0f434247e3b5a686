/**
 * Which 3D format a file is, from its content (magic bytes, header), with the file name's
 * extension only as a hint for cases the content cannot decide (a truncated binary STL).
 */
import { ModelLoadProblem } from './ModelLoadProblem.ts';

export type ModelFormat = 'ply' | 'obj' | 'stl-binary' | 'stl-ascii' | 'gltf' | 'glb';

export const FORMAT_NAMES: Record<ModelFormat, string> = {
  ply: 'PLY',
  obj: 'OBJ',
  'stl-binary': 'binary STL',
  'stl-ascii': 'ASCII STL',
  gltf: 'glTF',
  glb: 'GLB',
};

/** Extensions we know, and the formats each may hold. */
const EXTENSION_FORMATS: Record<string, readonly ModelFormat[]> = {
  ply: ['ply'],
  obj: ['obj'],
  stl: ['stl-binary', 'stl-ascii'],
  gltf: ['gltf', 'glb'],
  glb: ['glb', 'gltf'],
};

export const ACCEPTED_EXTENSIONS = Object.keys(EXTENSION_FORMATS).map((e) => `.${e}`);

export function extensionOf(fileName: string): string {
  const base = fileName.split(/[\\/]/).pop() ?? '';
  const dot = base.lastIndexOf('.');
  return dot > 0 ? base.slice(dot + 1).toLowerCase() : '';
}

export interface Detected {
  format: ModelFormat;
  /** Set when the name's extension says something else than the content. */
  note: string | null;
}

export function detectFormat(bytes: Uint8Array, fileName: string): Detected {
  const extension = extensionOf(fileName);
  const expected = EXTENSION_FORMATS[extension];
  const result = (format: ModelFormat): Detected => ({
    format,
    note:
      expected && !expected.includes(format)
        ? `the name ends in .${extension} but the content is ${FORMAT_NAMES[format]}; read as ${FORMAT_NAMES[format]}`
        : null,
  });

  if (bytes.length === 0) throw new ModelLoadProblem('the file is empty (0 bytes)');
  if (startsWith(bytes, 0, 'glTF')) return result('glb');
  if (startsWith(bytes, 0, 'ply') && (bytes[3] === 10 || bytes[3] === 13)) return result('ply');

  const head = bytes.subarray(0, Math.min(bytes.length, 4096));
  const text = looksLikeText(head);
  const first = firstNonSpace(head);

  if (bytes.length >= 84) {
    const declared = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
    if (84 + 50 * declared === bytes.length) return result('stl-binary');
  }
  if (text && first >= 0 && head[first] === 0x7b /* { */) return result('gltf');
  if (text && first >= 0 && startsWith(head, first, 'solid') && /\bfacet\b|\bendsolid\b/.test(decodeAscii(head)))
    return result('stl-ascii');
  if (text && /^[ \t]*(v|vn|vt|f|o|g|s|l|p|mtllib|usemtl)[ \t]/m.test(decodeAscii(head))) return result('obj');
  if (extension === 'stl' && !text) {
    if (bytes.length < 84)
      throw new ModelLoadProblem(
        `it is only ${bytes.length} bytes long, too short for an STL file (a binary STL starts with an 84-byte header)`,
      );
    return result('stl-binary');
  }
  if (extension === 'stl' && text && first >= 0 && startsWith(head, first, 'solid')) return result('stl-ascii');
  if (extension === 'ply' && startsWith(bytes, 0, 'ply')) return result('ply');

  const what = text ? 'text' : 'binary data';
  const hint = expected
    ? ` (the name ends in .${extension}, but the content is ${what} that does not match that format)`
    : extension
      ? ` (.${extension} is not a supported extension)`
      : '';
  throw new ModelLoadProblem(`its content is not a PLY, OBJ, STL, glTF or GLB model${hint}`);
}

function startsWith(bytes: Uint8Array, offset: number, ascii: string): boolean {
  if (offset + ascii.length > bytes.length) return false;
  for (let i = 0; i < ascii.length; i++) if (bytes[offset + i] !== ascii.charCodeAt(i)) return false;
  return true;
}

function firstNonSpace(bytes: Uint8Array): number {
  let i = 0;
  if (bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) i = 3; // UTF-8 byte order mark
  for (; i < bytes.length; i++) {
    const b = bytes[i];
    if (b !== 32 && b !== 9 && b !== 10 && b !== 13) return i;
  }
  return -1;
}

/** No NUL bytes and at most 2% control characters other than whitespace. */
function looksLikeText(bytes: Uint8Array): boolean {
  let control = 0;
  for (let i = 0; i < bytes.length; i++) {
    const b = bytes[i];
    if (b === 0) return false;
    if (b < 32 && b !== 9 && b !== 10 && b !== 13) control++;
  }
  return control <= bytes.length * 0.02;
}

function decodeAscii(bytes: Uint8Array): string {
  let text = '';
  for (let i = 0; i < bytes.length; i++) text += String.fromCharCode(bytes[i]);
  return text;
}
