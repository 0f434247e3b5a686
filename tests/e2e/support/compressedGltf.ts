/**
 * Compressed GLB test files, encoded at test time in Node from a known mesh with the
 * reference encoders (npm draco3d and meshoptimizer): KHR_draco_mesh_compression, and
 * EXT_meshopt_compression with KHR_mesh_quantization. Each writer also decodes or
 * dequantizes its own output and reports how many distinct vertex positions and triangles
 * it holds, so a test knows exactly what welding must give back.
 */
import draco3d from 'draco3d';
import { MeshoptEncoder } from 'meshoptimizer/encoder';
import { packGlb, type MeshData } from './badInputCorpus.ts';

export interface CompressedGlb {
  bytes: Uint8Array;
  /** Distinct positions after decoding (what welding keeps). */
  distinctPositions: number;
  triangles: number;
  /** Largest distance of a decoded vertex from its original position. */
  maxPositionError: number;
}

const FLOAT = 5126;
const SHORT = 5122;
const UNSIGNED_SHORT = 5123;
const UNSIGNED_INT = 5125;

function bounds(positions: ArrayLike<number>): { min: number[]; max: number[] } {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  return { min, max };
}

function distinctCount(positions: ArrayLike<number>): number {
  const seen = new Set<string>();
  for (let i = 0; i < positions.length; i += 3) seen.add(`${positions[i]},${positions[i + 1]},${positions[i + 2]}`);
  return seen.size;
}

/** Nearest decoded vertex for each original one (brute force: the test meshes are small). */
function maxNearestDistance(original: ArrayLike<number>, decoded: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < original.length; i += 3) {
    let best = Infinity;
    for (let j = 0; j < decoded.length; j += 3) {
      const d = Math.hypot(original[i] - decoded[j], original[i + 1] - decoded[j + 1], original[i + 2] - decoded[j + 2]);
      if (d < best) best = d;
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

function alignTo4(bytes: Uint8Array): Uint8Array {
  const out = new Uint8Array(Math.ceil(bytes.length / 4) * 4);
  out.set(bytes);
  return out;
}

/**
 * KHR_draco_mesh_compression: edgebreaker, positions quantized to `bits` bits over the
 * bounding box (16 bits: steps of 1/65535 of the largest extent).
 */
export async function writeDracoGlb(mesh: MeshData, bits = 16): Promise<CompressedGlb> {
  const encoderModule = await draco3d.createEncoderModule({});
  const decoderModule = await draco3d.createDecoderModule({});
  const vertexCount = mesh.positions.length / 3;
  const faceCount = mesh.indices.length / 3;

  const builder = new encoderModule.MeshBuilder();
  const dracoMesh = new encoderModule.Mesh();
  builder.AddFacesToMesh(dracoMesh, faceCount, Uint32Array.from(mesh.indices));
  const positionId = builder.AddFloatAttribute(dracoMesh, encoderModule.POSITION, vertexCount, 3, Float32Array.from(mesh.positions));
  const encoder = new encoderModule.Encoder();
  encoder.SetSpeedOptions(5, 5);
  encoder.SetAttributeQuantization(encoderModule.POSITION, bits);
  encoder.SetEncodingMethod(encoderModule.MESH_EDGEBREAKER_ENCODING);
  const encodedArray = new encoderModule.DracoInt8Array();
  const length = encoder.EncodeMeshToDracoBuffer(dracoMesh, encodedArray);
  if (length <= 0) throw new Error('draco3d: encoding failed');
  const encoded = new Uint8Array(length);
  for (let i = 0; i < length; i++) encoded[i] = encodedArray.GetValue(i) & 0xff;
  encoderModule.destroy(encodedArray);
  encoderModule.destroy(encoder);
  encoderModule.destroy(dracoMesh);
  encoderModule.destroy(builder);

  // Decode it again here: the accessor counts must be the decoded ones, and the test needs them.
  const decoder = new decoderModule.Decoder();
  const input = new decoderModule.DecoderBuffer();
  input.Init(new Int8Array(encoded.buffer), encoded.length);
  const decodedMesh = new decoderModule.Mesh();
  const status = decoder.DecodeBufferToMesh(input, decodedMesh);
  if (!status.ok()) throw new Error(`draco3d: decoding its own output failed: ${status.error_msg()}`);
  const points = decodedMesh.num_points();
  const triangles = decodedMesh.num_faces();
  const attribute = decoder.GetAttributeByUniqueId(decodedMesh, positionId);
  const values = new decoderModule.DracoFloat32Array();
  decoder.GetAttributeFloatForAllPoints(decodedMesh, attribute, values);
  const decoded = new Float32Array(points * 3);
  for (let i = 0; i < decoded.length; i++) decoded[i] = values.GetValue(i);
  for (const object of [values, decodedMesh, input, decoder]) decoderModule.destroy(object);

  const { min, max } = bounds(decoded);
  const json = {
    asset: { version: '2.0', generator: 'loading tests (draco3d)' },
    extensionsUsed: ['KHR_draco_mesh_compression'],
    extensionsRequired: ['KHR_draco_mesh_compression'],
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [
      {
        primitives: [
          {
            attributes: { POSITION: 0 },
            indices: 1,
            mode: 4,
            extensions: { KHR_draco_mesh_compression: { bufferView: 0, attributes: { POSITION: positionId } } },
          },
        ],
      },
    ],
    // Draco accessors have no bufferView: their data is the decoded stream.
    accessors: [
      { componentType: FLOAT, count: points, type: 'VEC3', min, max },
      { componentType: UNSIGNED_INT, count: 3 * triangles, type: 'SCALAR' },
    ],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: encoded.length }],
    buffers: [{ byteLength: alignTo4(encoded).length }],
  };
  return {
    bytes: packGlb(json, encoded),
    distinctPositions: distinctCount(decoded),
    triangles,
    maxPositionError: maxNearestDistance(mesh.positions, decoded),
  };
}

/**
 * EXT_meshopt_compression of a KHR_mesh_quantization mesh, as gltfpack writes them:
 * positions as signed 16-bit integers (x, y, z, padding) with the node's scale and
 * translation undoing the quantization, uint16 or uint32 indices; the vertex and index
 * streams meshopt-encoded in the BIN chunk, the uncompressed layout a fallback buffer
 * without data.
 */
export async function writeMeshoptGlb(mesh: MeshData): Promise<CompressedGlb> {
  await MeshoptEncoder.ready;
  const vertexCount = mesh.positions.length / 3;
  const { min, max } = bounds(mesh.positions);
  const center = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
  const step = Math.max(...[0, 1, 2].map((k) => max[k] - min[k])) / 2 / 32767;
  const quantized = new Int16Array(vertexCount * 4);
  for (let v = 0; v < vertexCount; v++) {
    for (let k = 0; k < 3; k++) quantized[4 * v + k] = Math.round((mesh.positions[3 * v + k] - center[k]) / step);
  }
  const indices = vertexCount <= 0xffff ? Uint16Array.from(mesh.indices) : Uint32Array.from(mesh.indices);
  const indexSize = indices.BYTES_PER_ELEMENT;

  // Version 0 of the vertex codec, the one EXT_meshopt_compression specifies.
  const vertexStream = MeshoptEncoder.encodeGltfBuffer(new Uint8Array(quantized.buffer), vertexCount, 8, 'ATTRIBUTES', 0);
  const indexStream = MeshoptEncoder.encodeGltfBuffer(new Uint8Array(indices.buffer), indices.length, indexSize, 'TRIANGLES');
  // Each stream starts 4-byte aligned; its byteLength is its exact length (the decoder checks it).
  const indexOffset = alignTo4(vertexStream).length;
  const bin = new Uint8Array(indexOffset + indexStream.length);
  bin.set(vertexStream);
  bin.set(indexStream, indexOffset);

  const qMin = [0, 1, 2].map((k) => {
    let m = Infinity;
    for (let v = 0; v < vertexCount; v++) m = Math.min(m, quantized[4 * v + k]);
    return m;
  });
  const qMax = [0, 1, 2].map((k) => {
    let m = -Infinity;
    for (let v = 0; v < vertexCount; v++) m = Math.max(m, quantized[4 * v + k]);
    return m;
  });
  const rawVertexBytes = vertexCount * 8;
  const rawIndexBytes = indices.length * indexSize;
  const json = {
    asset: { version: '2.0', generator: 'loading tests (meshoptimizer)' },
    extensionsUsed: ['EXT_meshopt_compression', 'KHR_mesh_quantization'],
    extensionsRequired: ['EXT_meshopt_compression', 'KHR_mesh_quantization'],
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, translation: center, scale: [step, step, step] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, mode: 4 }] }],
    accessors: [
      { bufferView: 0, componentType: SHORT, count: vertexCount, type: 'VEC3', min: qMin, max: qMax },
      { bufferView: 1, componentType: indexSize === 2 ? UNSIGNED_SHORT : UNSIGNED_INT, count: indices.length, type: 'SCALAR' },
    ],
    bufferViews: [
      {
        buffer: 1,
        byteOffset: 0,
        byteLength: rawVertexBytes,
        byteStride: 8,
        target: 34962,
        extensions: {
          EXT_meshopt_compression: {
            buffer: 0,
            byteOffset: 0,
            byteLength: vertexStream.length,
            byteStride: 8,
            mode: 'ATTRIBUTES',
            count: vertexCount,
          },
        },
      },
      {
        buffer: 1,
        byteOffset: rawVertexBytes,
        byteLength: rawIndexBytes,
        target: 34963,
        extensions: {
          EXT_meshopt_compression: {
            buffer: 0,
            byteOffset: indexOffset,
            byteLength: indexStream.length,
            byteStride: indexSize,
            mode: 'TRIANGLES',
            count: indices.length,
          },
        },
      },
    ],
    buffers: [
      { byteLength: alignTo4(bin).length },
      { byteLength: rawVertexBytes + rawIndexBytes, extensions: { EXT_meshopt_compression: { fallback: true } } },
    ],
  };
  // What a reader gets back: the dequantized positions, in float32 as three's loader computes them.
  const dequantized = new Float32Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) {
    for (let k = 0; k < 3; k++) dequantized[3 * v + k] = center[k] + step * quantized[4 * v + k];
  }
  return {
    bytes: packGlb(json, bin),
    distinctPositions: distinctCount(dequantized),
    triangles: indices.length / 3,
    maxPositionError: maxNearestDistance(mesh.positions, dequantized),
  };
}
