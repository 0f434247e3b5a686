/**
 * glTF and GLB through three's GLTFLoader (meshopt, Draco where allowed), after checks of our
 * own: version, required extensions, triangle counts from the accessors, and external
 * buffers, which come from the files given with it or, for a URL load, through the app's
 * download path (ParseOptions.fetchBuffer: http(s) only, under the size limit) rather than
 * by three's loader. See parseModel.ts.
 */
import { LoadingManager, MeshBasicMaterial, type Object3D } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { fileSizeProblem, formatBytes, triangleCountProblem } from './limits.ts';
import { findSibling, uriFileName } from './siblingFiles.ts';
import { checkModelUrl } from './modelUrl.ts';
import { mergeObject3D } from './mergeObject3D.ts';
import { listNames, messageOf, type RawMesh } from './rawMesh.ts';
import type { ParseOptions } from './parseOptions.ts';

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

export async function parseGltf(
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
  // Those of a URL load come through options.fetchBuffer, http(s) only and under the size
  // limit (the declared sizes are checked first, the bytes as they arrive), not through
  // three's loader, which would fetch any URI without a limit.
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
  const externalBuffers: Map<string, Blob> = options.baseUrl
    ? await downloadBuffers(json, resourcePath, buffer.byteLength, options.fetchBuffer)
    : siblingFiles;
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

/**
 * A URL-loaded glTF's external buffers, by absolute address: http(s) only, downloaded by
 * `fetchBuffer` (the app's own download path), the size limit counted over them all.
 */
async function downloadBuffers(
  json: GltfJson,
  resourcePath: string,
  ownBytes: number,
  fetchBuffer: ParseOptions['fetchBuffer'],
): Promise<Map<string, Blob>> {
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
    if (!fetchBuffer) throw new ModelLoadProblem(`its mesh data is in the separate file "${name}", and nothing here can download it`);
    let bytes: ArrayBuffer;
    try {
      bytes = await fetchBuffer(url.href, name);
    } catch (error) {
      throw new ModelLoadProblem(
        `its mesh data is in the separate file "${name}", which could not be downloaded from ${url.href} (${messageOf(error)})`,
      );
    }
    total += bytes.byteLength;
    const sizeProblem = fileSizeProblem(total);
    if (sizeProblem) throw new ModelLoadProblem(sizeProblem.replace('the file is', 'with the buffer files it downloads it is'));
    buffers.set(url.href, new Blob([bytes]));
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
