/**
 * Reads a model file into one triangle mesh: PLY (ascii and binary), OBJ, STL (ascii and
 * binary) and glTF/GLB, each through three.js's own loader, after checks of our own that
 * turn bad input into a sentence saying what is wrong. Every mesh of the file is merged
 * into one, with its node transforms (and glTF instancing) applied. A .gltf's external
 * buffers come from the files given with it (a drop or pick of several files) or, for a URL,
 * from beside it on the server. Runs in the loader
 * Worker (see parseWorker.ts) and in Node (unit tests, benchmark).
 */
import { BufferGeometry, LoadingManager, Matrix4, MeshBasicMaterial, Vector3, type InstancedMesh, type Mesh, type Object3D } from 'three';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { detectFormat, FORMAT_NAMES, type ModelFormat } from './detectFormat.ts';
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { readPlyHeader, minimumBinarySize } from './plyHeader.ts';
import { fileSizeProblem, formatBytes, formatCount, triangleCountProblem } from './limits.ts';
import { validateTriangles } from '../geometry/validateTriangles.ts';
import { parseObj } from '../geometry/parseObj.ts';
import { findSibling, uriFileName } from './siblingFiles.ts';
import { checkModelUrl } from './modelUrl.ts';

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

export interface ParseOptions {
  /** Where relative URIs of a .gltf resolve (a URL load). */
  baseUrl?: string;
  /**
   * The other files dropped or picked with this one (a .gltf's .bin, its textures). Without
   * baseUrl, a relative buffer URI must name one of them; they are read only when named.
   */
  siblings?: readonly File[];
  /**
   * Whether Draco-compressed glTF may be decoded. three's DRACOLoader finds its decoder
   * (three/addons/libs/draco) through `new URL(..., import.meta.url)`, which Vite bundles as
   * assets of this app: no other host is contacted. Off in Node, which cannot start its Workers.
   */
  draco?: boolean;
  onStage?: (stage: string) => void;
}

export async function parseModel(buffer: ArrayBuffer, fileName: string, options: ParseOptions = {}): Promise<ParsedModel> {
  const sizeProblem = fileSizeProblem(buffer.byteLength);
  if (sizeProblem) throw new ModelLoadProblem(sizeProblem);
  const bytes = new Uint8Array(buffer);
  const { format, note } = detectFormat(bytes, fileName);
  const notes = note ? [note] : [];
  options.onStage?.(`reading ${FORMAT_NAMES[format]}`);
  let mesh: RawMesh;
  switch (format) {
    case 'ply':
      mesh = parsePly(buffer, bytes, notes);
      break;
    case 'stl-binary':
      mesh = parseBinaryStl(buffer, notes);
      break;
    case 'stl-ascii':
      mesh = parseAsciiStl(buffer, bytes);
      break;
    case 'obj':
      mesh = parseObjFile(bytes, notes);
      break;
    case 'gltf':
    case 'glb':
      mesh = await parseGltf(buffer, bytes, format, fileName, notes, options);
      break;
  }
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
    if (format === 'obj') throw new ModelLoadProblem(objDiagnosis(bytes) ?? check.problem);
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

interface RawMesh {
  positions: Float32Array;
  indices: Uint32Array | null;
  meshCount: number;
  /** Which of options.siblings were read (a .gltf's buffers). */
  usedSiblings?: Set<File>;
}

// ---------------------------------------------------------------------------- PLY

function parsePly(buffer: ArrayBuffer, bytes: Uint8Array, notes: string[]): RawMesh {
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

  let geometry: BufferGeometry;
  try {
    geometry = new PLYLoader().parse(buffer);
  } catch (error) {
    throw new ModelLoadProblem(`${declared}, but reading them failed (${messageOf(error)}): the file is truncated or corrupt`);
  }
  const position = geometry.getAttribute('position');
  if (!position || position.count !== vertex.count) {
    throw new ModelLoadProblem(
      `${declared}, but ${formatCount(position?.count ?? 0)} vertices could be read: the file is truncated or corrupt`,
    );
  }
  const index = geometry.getIndex();
  const triangles = index ? index.count / 3 : 0;
  if (triangles === 0)
    throw new ModelLoadProblem(
      `none of its ${formatCount(face.count)} PLY faces is a triangle or a quad (three's PLYLoader reads faces with 3 or 4 corners)`,
    );
  if (triangles < face.count) notes.push('some PLY faces have more than 4 corners and were skipped');
  return { positions: toFloat32(position.array), indices: toUint32(index!.array), meshCount: 1 };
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

// ---------------------------------------------------------------------------- STL

function parseBinaryStl(buffer: ArrayBuffer, notes: string[]): RawMesh {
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

function parseAsciiStl(buffer: ArrayBuffer, bytes: Uint8Array): RawMesh {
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

// ---------------------------------------------------------------------------- OBJ

function parseObjFile(bytes: Uint8Array, notes: string[]): RawMesh {
  const faceLines = countLinesStartingWith(bytes, 0x66 /* f */);
  const limit = triangleCountProblem(faceLines, 'it has at least');
  if (limit) throw new ModelLoadProblem(limit);
  const text = new TextDecoder().decode(bytes);
  const group = new OBJLoader().parse(text);
  const merged = mergeObject3D(group, notes, 'OBJ');
  // three's OBJLoader skips face lines it cannot use; every "f" line makes at least one triangle.
  const triangles = (merged.indices ? merged.indices.length : merged.positions.length / 3) / 3;
  if (triangles < faceLines) {
    const diagnosis = objDiagnosis(bytes);
    if (diagnosis) throw new ModelLoadProblem(diagnosis);
    notes.push(`${formatCount(faceLines - triangles)} OBJ face lines could not be read and were skipped`);
  }
  return merged;
}

/** Lines whose first non-blank character is `first` followed by a blank. */
function countLinesStartingWith(bytes: Uint8Array, first: number): number {
  let count = 0;
  let atLineStart = true;
  for (let i = 0; i < bytes.length; i++) {
    const b = bytes[i];
    if (b === 10 || b === 13) atLineStart = true;
    else if (atLineStart && b !== 32 && b !== 9) {
      if (b === first && (bytes[i + 1] === 32 || bytes[i + 1] === 9)) count++;
      atLineStart = false;
    }
  }
  return count;
}

/** The line-precise message of our own OBJ reader, for a file three's loader read into bad numbers. */
function objDiagnosis(bytes: Uint8Array): string | null {
  try {
    parseObj(new TextDecoder().decode(bytes));
    return null;
  } catch (error) {
    return messageOf(error).replace(/^parseObj:\s*/, '');
  }
}

// ---------------------------------------------------------------------------- glTF

interface GltfJson {
  asset?: { version?: string };
  buffers?: { uri?: string; byteLength?: number }[];
  accessors?: { count?: number }[];
  meshes?: { primitives?: { mode?: number; indices?: number; attributes?: Record<string, number> }[] }[];
  extensionsUsed?: string[];
  extensionsRequired?: string[];
}

const GLTF_MODE_NAMES = ['points', 'lines', 'line loops', 'line strips'];
const SUPPORTED_REQUIRED_EXTENSIONS = new Set([
  'KHR_draco_mesh_compression',
  'EXT_meshopt_compression',
  'KHR_meshopt_compression',
  'KHR_mesh_quantization',
  'EXT_mesh_gpu_instancing',
  'KHR_texture_transform',
  'KHR_materials_unlit',
  'KHR_texture_basisu',
  'EXT_texture_webp',
  'EXT_texture_avif',
]);

async function parseGltf(
  buffer: ArrayBuffer,
  bytes: Uint8Array,
  format: 'gltf' | 'glb',
  fileName: string,
  notes: string[],
  options: ParseOptions,
): Promise<RawMesh> {
  const json = format === 'glb' ? glbJson(bytes) : parseJson(new TextDecoder().decode(bytes));
  if (typeof json !== 'object' || json === null || Array.isArray(json))
    throw new ModelLoadProblem('its JSON is not a glTF document (not an object)');
  const version = json.asset?.version;
  if (typeof version !== 'string' || !version.startsWith('2'))
    throw new ModelLoadProblem(`it is not glTF 2.0 (asset.version is ${JSON.stringify(version ?? null)})`);
  // GLTFLoader resolves relative URIs against a folder, not against the file's own URL.
  const resourcePath = options.baseUrl ? new URL('./', options.baseUrl).href : '';
  // External buffers of a dropped or picked file: each must be one of the files given with it.
  // Those of a URL load are fetched here, http(s) only and under the size limit (a file's
  // declared sizes are checked first, the bytes that arrive as they come), not by three's
  // loader, which would fetch any URI without a limit.
  const siblingFiles = options.baseUrl
    ? new Map<string, File>()
    : siblingBuffers(json, fileName, buffer.byteLength, options.siblings ?? []);
  if (options.baseUrl) checkDeclaredBufferSizes(json, buffer.byteLength);
  for (const extension of json.extensionsRequired ?? []) {
    if (!SUPPORTED_REQUIRED_EXTENSIONS.has(extension))
      throw new ModelLoadProblem(`it requires the glTF extension ${extension}, which is not supported`);
    if (extension === 'KHR_draco_mesh_compression' && !options.draco)
      throw new ModelLoadProblem('it is Draco-compressed, and no Draco decoder is available here');
  }

  // Count triangles from the accessors before anything is decoded.
  let triangles = 0;
  const otherModes = new Map<number, number>();
  for (const mesh of json.meshes ?? []) {
    for (const primitive of mesh.primitives ?? []) {
      const mode = primitive.mode ?? 4;
      const accessor = primitive.indices ?? primitive.attributes?.POSITION;
      const count = accessor !== undefined ? (json.accessors?.[accessor]?.count ?? 0) : 0;
      if (mode === 4) triangles += Math.floor(count / 3);
      else if (mode === 5 || mode === 6) triangles += Math.max(0, count - 2);
      else otherModes.set(mode, (otherModes.get(mode) ?? 0) + 1);
    }
  }
  const limit = triangleCountProblem(triangles, 'its accessors declare');
  if (limit) throw new ModelLoadProblem(limit);
  if (triangles === 0) {
    if (otherModes.size > 0) {
      const kinds = [...otherModes.keys()].map((m) => GLTF_MODE_NAMES[m] ?? `mode ${m}`).join(' and ');
      throw new ModelLoadProblem(`its meshes are ${kinds} only, not triangles, so there is no surface to shade`);
    }
    throw new ModelLoadProblem('it has no triangle meshes');
  }
  if (otherModes.size > 0) notes.push('point and line primitives were skipped');

  // three's documented way to load a .gltf from dropped files: its loaders fetch object URLs of them.
  const externalBuffers: Map<string, Blob> = options.baseUrl ? await downloadBuffers(json, resourcePath, buffer.byteLength) : siblingFiles;
  const objectUrls = new Map<string, string>();
  for (const [uri, file] of externalBuffers) objectUrls.set(uri, URL.createObjectURL(file));
  const manager = new LoadingManager();
  // three asks for buffer URLs it resolved itself: match them as absolute addresses. A URL
  // load's buffers were all fetched above, so nothing else leaves for the network.
  const absolute = (url: string) => {
    try {
      return new URL(url, resourcePath || undefined).href;
    } catch {
      return url;
    }
  };
  manager.setURLModifier(
    (url) =>
      objectUrls.get(url) ??
      objectUrls.get(absolute(url)) ??
      (options.baseUrl && !/^(data|blob):/i.test(url) ? 'data:application/octet-stream,' : url),
  );
  const loader = new GLTFLoader(manager);
  loader.setMeshoptDecoder(MeshoptDecoder);
  let draco: DRACOLoader | null = null;
  if ((json.extensionsUsed ?? []).includes('KHR_draco_mesh_compression') && options.draco) {
    draco = new DRACOLoader();
    loader.setDRACOLoader(draco);
  }
  // Geometry only: skip materials and so every texture decode.
  loader.register(() => ({ name: 'geometry_only', loadMaterial: () => Promise.resolve(new MeshBasicMaterial()) }) as never);
  let scene: Object3D;
  try {
    const gltf = await loader.parseAsync(buffer, resourcePath);
    scene = gltf.scene ?? gltf.scenes?.[0];
    if (!scene) throw new Error('it has no scene');
  } catch (error) {
    if (error instanceof ModelLoadProblem) throw error;
    const failedBuffer = /Failed to load buffer "([^"]+)"/.exec(messageOf(error))?.[1];
    if (failedBuffer !== undefined && options.baseUrl) {
      throw new ModelLoadProblem(
        `its mesh data is in the separate file "${uriFileName(failedBuffer)}", which could not be downloaded from ${new URL(failedBuffer, resourcePath).href}`,
      );
    }
    throw new ModelLoadProblem(`three's GLTFLoader could not read it: ${messageOf(error).replace(/^THREE\.GLTFLoader:\s*/, '')}`);
  } finally {
    draco?.dispose();
    for (const url of objectUrls.values()) URL.revokeObjectURL(url);
  }
  return { ...mergeObject3D(scene, notes, format === 'glb' ? 'GLB' : 'glTF'), usedSiblings: new Set(siblingFiles.values()) };
}

/**
 * For each relative buffer URI of a file load, the given file it names. Refuses, naming
 * them, URIs that no given file matches, and buffers that together exceed the size limit.
 */
function siblingBuffers(json: GltfJson, fileName: string, ownBytes: number, siblings: readonly File[]): Map<string, File> {
  const found = new Map<string, File>();
  const missing: string[] = [];
  for (const { uri } of json.buffers ?? []) {
    if (uri === undefined || /^data:/i.test(uri) || found.has(uri)) continue;
    const file = findSibling(uri, siblings);
    if (file) found.set(uri, file);
    else if (!missing.includes(uriFileName(uri))) missing.push(uriFileName(uri));
  }
  if (missing.length > 0) {
    const given = siblings.length > 0 ? ` (given with it: ${listNames(siblings.map((f) => f.name))})` : '';
    const files =
      missing.length === 1 ? `the separate file ${listNames(missing)}, which was` : `the separate files ${listNames(missing)}, which were`;
    throw new ModelLoadProblem(
      `its mesh data is in ${files} not given with it${given}: drop "${fileName}" together with ${missing.length === 1 ? 'that file' : 'those files'}, or select them all in the file picker`,
    );
  }
  const total = ownBytes + [...new Set(found.values())].reduce((sum, file) => sum + file.size, 0);
  const sizeProblem = fileSizeProblem(total);
  if (sizeProblem) throw new ModelLoadProblem(sizeProblem.replace('the file is', `with its buffer files it is`));
  return found;
}

/** Refuses a URL-loaded glTF whose external buffers, by their declared byteLength, exceed the size limit. */
/** A URL-loaded glTF's external buffers, by absolute address: http(s) only, the size limit counted over the bytes received. */
async function downloadBuffers(json: GltfJson, resourcePath: string, ownBytes: number): Promise<Map<string, Blob>> {
  const buffers = new Map<string, Blob>();
  let total = ownBytes;
  for (const { uri } of json.buffers ?? []) {
    if (uri === undefined || /^data:/i.test(uri)) continue;
    const name = uriFileName(uri);
    let href: string;
    try {
      href = new URL(uri, resourcePath).href;
    } catch {
      throw new ModelLoadProblem(`its buffer URI "${name}" is not a valid address`);
    }
    const { url, problem } = checkModelUrl(href);
    if (!url) throw new ModelLoadProblem(`its mesh data "${name}" cannot be loaded: ${problem}`);
    if (buffers.has(url.href)) continue;
    const unreachable = (why: string) =>
      new ModelLoadProblem(`its mesh data is in the separate file "${name}", which could not be downloaded from ${url.href} (${why})`);
    let response: Response;
    try {
      response = await fetch(url);
    } catch (error) {
      throw unreachable(messageOf(error));
    }
    if (!response.ok || !response.body) throw unreachable(`HTTP ${response.status}`);
    const chunks: Uint8Array[] = [];
    const reader = response.body.getReader();
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      const sizeProblem = fileSizeProblem(total);
      if (sizeProblem) {
        await reader.cancel();
        throw new ModelLoadProblem(sizeProblem.replace('the file is', 'with the buffer files it downloads it is'));
      }
      chunks.push(value);
    }
    buffers.set(url.href, new Blob(chunks as BlobPart[]));
  }
  return buffers;
}

function checkDeclaredBufferSizes(json: GltfJson, ownBytes: number): void {
  let total = ownBytes;
  for (const { uri, byteLength } of json.buffers ?? []) {
    if (uri !== undefined && !/^data:/i.test(uri) && typeof byteLength === 'number' && byteLength > 0) total += byteLength;
  }
  const sizeProblem = fileSizeProblem(total);
  if (sizeProblem) throw new ModelLoadProblem(sizeProblem.replace('the file is', 'with the buffer files it declares it is'));
}

/** "a", "a" and "b", "a", "b" and 3 more. */
function listNames(names: string[]): string {
  const quoted = names.map((n) => `"${n}"`);
  if (quoted.length <= 1) return quoted.join('');
  if (quoted.length <= 3) return `${quoted.slice(0, -1).join(', ')} and ${quoted[quoted.length - 1]}`;
  return `${quoted.slice(0, 2).join(', ')} and ${quoted.length - 2} more`;
}

function parseJson(text: string): GltfJson {
  try {
    return JSON.parse(text) as GltfJson;
  } catch (error) {
    throw new ModelLoadProblem(`it starts like glTF JSON but is not valid JSON (${messageOf(error)}): the file is truncated or corrupt`);
  }
}

function glbJson(bytes: Uint8Array): GltfJson {
  if (bytes.length < 20)
    throw new ModelLoadProblem(`it is only ${bytes.length} bytes long, too short for a GLB file (12-byte header and a JSON chunk)`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  const length = view.getUint32(8, true);
  if (version !== 2) throw new ModelLoadProblem(`it is GLB version ${version}; only version 2 is supported`);
  if (length > bytes.length)
    throw new ModelLoadProblem(
      `its GLB header declares ${formatBytes(length)}, but the file has only ${formatBytes(bytes.length)}: it is truncated`,
    );
  const chunkLength = view.getUint32(12, true);
  const chunkType = view.getUint32(16, true);
  if (chunkType !== 0x4e4f534a /* JSON */) throw new ModelLoadProblem('its first GLB chunk is not JSON');
  if (20 + chunkLength > bytes.length) throw new ModelLoadProblem('its GLB JSON chunk runs past the end of the file: it is truncated');
  let offset = 20 + chunkLength;
  while (offset + 8 <= length) {
    const binLength = view.getUint32(offset, true);
    if (offset + 8 + binLength > bytes.length)
      throw new ModelLoadProblem('its GLB binary chunk runs past the end of the file: it is truncated');
    offset += 8 + binLength;
  }
  return parseJson(new TextDecoder().decode(bytes.subarray(20, 20 + chunkLength)));
}

// ---------------------------------------------------------------------------- merging

/** All triangle meshes under `root`, in world space, as one mesh. */
export function mergeObject3D(root: Object3D, notes: string[], formatLabel: string): RawMesh {
  root.updateMatrixWorld(true);
  const meshes: Mesh[] = [];
  let lines = 0;
  let points = 0;
  root.traverse((object) => {
    const o = object as Object3D & { isMesh?: boolean; isLine?: boolean; isPoints?: boolean };
    if (o.isMesh) meshes.push(o as Mesh);
    else if (o.isLine) lines++;
    else if (o.isPoints) points++;
  });
  const usable = meshes.filter((m) => m.geometry.getAttribute('position') !== undefined);
  if (usable.length === 0) {
    if (lines || points) {
      const kinds = [lines ? `${lines} line object(s)` : '', points ? `${points} point object(s)` : ''].filter(Boolean).join(' and ');
      throw new ModelLoadProblem(`its ${formatLabel} content is ${kinds} only, with no faces, so there is no surface to shade`);
    }
    throw new ModelLoadProblem(`it has no faces: no triangle mesh in the ${formatLabel} content`);
  }
  if (lines || points) notes.push(`${lines + points} line or point objects were skipped`);

  const instancesOf = (m: Mesh) => ((m as InstancedMesh).isInstancedMesh ? (m as InstancedMesh).count : 1);
  const soup = usable.every((m) => m.geometry.getIndex() === null && instancesOf(m) === 1);
  let vertexTotal = 0;
  let cornerTotal = 0;
  for (const m of usable) {
    const position = m.geometry.getAttribute('position');
    const index = m.geometry.getIndex();
    const instances = instancesOf(m);
    vertexTotal += position.count * instances;
    cornerTotal += (index ? index.count : position.count - (position.count % 3)) * instances;
  }
  const limit = triangleCountProblem(cornerTotal / 3, 'its meshes have');
  if (limit) throw new ModelLoadProblem(limit);

  const positions = new Float32Array(vertexTotal * 3);
  const indices = soup ? null : new Uint32Array(cornerTotal);
  const vertex = new Vector3();
  const matrix = new Matrix4();
  const instanceMatrix = new Matrix4();
  let vertexOffset = 0;
  let cornerOffset = 0;
  for (const m of usable) {
    const position = m.geometry.getAttribute('position');
    const index = m.geometry.getIndex();
    for (let instance = 0; instance < instancesOf(m); instance++) {
      matrix.copy(m.matrixWorld);
      if ((m as InstancedMesh).isInstancedMesh) {
        (m as InstancedMesh).getMatrixAt(instance, instanceMatrix);
        matrix.multiply(instanceMatrix);
      }
      const identity = matrix.equals(IDENTITY);
      for (let i = 0; i < position.count; i++) {
        vertex.fromBufferAttribute(position, i);
        if (!identity) vertex.applyMatrix4(matrix);
        const o = 3 * (vertexOffset + i);
        positions[o] = vertex.x;
        positions[o + 1] = vertex.y;
        positions[o + 2] = vertex.z;
      }
      if (indices) {
        if (index) {
          for (let i = 0; i < index.count; i++) indices[cornerOffset + i] = index.getX(i) + vertexOffset;
          cornerOffset += index.count;
        } else {
          const corners = position.count - (position.count % 3);
          for (let i = 0; i < corners; i++) indices[cornerOffset + i] = vertexOffset + i;
          cornerOffset += corners;
        }
      }
      vertexOffset += position.count;
    }
    m.geometry.dispose();
  }
  return { positions, indices, meshCount: usable.length };
}

const IDENTITY = new Matrix4();

function toFloat32(array: ArrayLike<number>): Float32Array {
  return array instanceof Float32Array ? array : Float32Array.from(array);
}

function toUint32(array: ArrayLike<number>): Uint32Array {
  return array instanceof Uint32Array ? array : Uint32Array.from(array);
}

function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
