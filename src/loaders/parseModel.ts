/**
 * Reads a model file into one triangle mesh: PLY (ascii and binary: parsePly.ts), OBJ
 * (parseObjModel.ts), STL (ascii and binary: parseStl.ts) and glTF/GLB (parseGltf.ts), after
 * checks of our own that turn bad input into a sentence saying what is wrong. Binary PLY has
 * its own reader (plyBinary.ts); the others go through three.js's loaders. Every mesh of the file is merged
 * into one, with its node transforms (and glTF instancing) applied. A .gltf's external
 * buffers come from the files given with it (a drop or pick of several files) or, for a URL,
 * from beside it on the server. Runs in the loader
 * Worker (src/workers/parseWorker.ts) and in Node (unit tests, benchmark).
 * A File is read by parseModel itself: a big binary PLY then never sits whole in memory.
 */
import { detectFormat, FORMAT_NAMES, type ModelFormat } from './detectFormat.ts';
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { fileSizeProblem, formatCount, triangleCountProblem } from './limits.ts';
import { validateTriangles } from '../geometry/validateTriangles.ts';
import { listNames, type RawMesh } from './rawMesh.ts';
import type { ParseOptions } from './parseOptions.ts';

export interface ParsedModel {
  positions: Float32Array;
  /** null: a triangle soup, every 3 vertices one triangle. */
  indices: Uint32Array | null;
  format: ModelFormat;
  formatName: string;
  meshCount: number;
  vertexCount: number;
  triangleCount: number;
  degenerateCount: number;
  /** Things the user may want to know that did not stop the load. */
  notes: string[];
}

/** Bytes read first from a File: its format, and a PLY's whole header (readPlyHeader reads up to 64 KiB). */
const HEAD_BYTES = 1 << 16;

/**
 * @param source the file's bytes, or a File (a Blob), which is read here: a binary PLY in
 *   pieces (parsePlyPieces), anything else whole, its bytes freed once read.
 */
export async function parseModel(source: ArrayBuffer | Blob, fileName: string, options: ParseOptions = {}): Promise<ParsedModel> {
  const sizeProblem = fileSizeProblem(source instanceof Blob ? source.size : source.byteLength);
  if (sizeProblem) throw new ModelLoadProblem(sizeProblem);
  if (!(source instanceof Blob)) return parseBytes(source, fileName, options);
  const head = new Uint8Array(await source.slice(0, HEAD_BYTES).arrayBuffer());
  if (head.length > 4 && head[0] === 0x70 && head[1] === 0x6c && head[2] === 0x79 && (head[3] === 10 || head[3] === 13)) {
    const { format, note } = detectFormat(head, fileName);
    const notes = note ? [note] : [];
    options.onStage?.(`reading ${FORMAT_NAMES[format]}`);
    const mesh = await (await import('./parsePly.ts')).parsePlyPieces(source, head, notes);
    if (mesh) return checkedModel(mesh, format, notes, options);
  }
  const buffer = await source.arrayBuffer();
  const parsed = await parseBytes(buffer, fileName, options);
  // No reader returns a view of the file's bytes: free them now rather than at some later GC.
  (buffer as ArrayBuffer & { transfer?: (length: number) => ArrayBuffer }).transfer?.(0);
  return parsed;
}

async function parseBytes(buffer: ArrayBuffer, fileName: string, options: ParseOptions): Promise<ParsedModel> {
  const bytes = new Uint8Array(buffer);
  const { format, note } = detectFormat(bytes, fileName);
  const notes = note ? [note] : [];
  options.onStage?.(`reading ${FORMAT_NAMES[format]}`);
  // Each format's reader is its own chunk: a PLY load does not wait for the glTF loader's code.
  let mesh: RawMesh;
  switch (format) {
    case 'ply':
      mesh = await (await import('./parsePly.ts')).parsePly(buffer, bytes, notes);
      break;
    case 'stl-binary':
      mesh = (await import('./parseStl.ts')).parseBinaryStl(buffer, notes);
      break;
    case 'stl-ascii':
      mesh = (await import('./parseStl.ts')).parseAsciiStl(buffer, bytes);
      break;
    case 'obj':
      mesh = (await import('./parseObjModel.ts')).parseObjFile(bytes, notes);
      break;
    case 'gltf':
    case 'glb':
      mesh = await (await import('./parseGltf.ts')).parseGltf(buffer, bytes, format, fileName, notes, options);
      break;
  }
  return checkedModel(mesh, format, notes, options, bytes);
}

/** The checks every format's mesh goes through, then the model. `bytes` is the whole file, when it was read whole. */
async function checkedModel(
  mesh: RawMesh,
  format: ModelFormat,
  notes: string[],
  options: ParseOptions,
  bytes?: Uint8Array,
): Promise<ParsedModel> {
  const unused = (options.siblings ?? []).filter((file) => !mesh.usedSiblings?.has(file));
  if (unused.length > 0)
    notes.push(
      `${unused.length === 1 ? 'the other file' : `the ${unused.length} other files`} given with it ${unused.length === 1 ? 'was' : 'were'} not used: ${listNames(unused.map((f) => f.name))}`,
    );
  options.onStage?.('checking triangles');
  const limit = triangleCountProblem((mesh.indices ? mesh.indices.length : mesh.positions.length / 3) / 3);
  if (limit) throw new ModelLoadProblem(limit);
  const check = validateTriangles(mesh.positions, mesh.indices);
  if (check.problem) {
    // three's OBJLoader turns a bad index into NaN coordinates; our own reader names the line.
    if (format === 'obj' && bytes) throw new ModelLoadProblem((await import('./parseObjModel.ts')).objDiagnosis(bytes) ?? check.problem);
    throw new ModelLoadProblem(check.problem);
  }
  if (check.degenerateCount > 0) notes.push(`${formatCount(check.degenerateCount)} degenerate faces (zero area) are dropped`);
  return {
    positions: mesh.positions,
    indices: mesh.indices,
    format,
    formatName: FORMAT_NAMES[format],
    meshCount: mesh.meshCount,
    vertexCount: mesh.positions.length / 3,
    triangleCount: check.triangleCount,
    degenerateCount: check.degenerateCount,
    notes,
  };
}
