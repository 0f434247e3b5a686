/**
 * A reader of binary PLY bodies (either byte order) straight into the mesh's typed arrays:
 * one pass over the bytes, no intermediate JS arrays (three's PLYLoader pushes every value
 * into a number[] first, which for a 2M-triangle file costs seconds and hundreds of MB).
 * Faces of 3 corners become one triangle, quads two (0 1 2, 0 2 3, as PLYLoader splits them);
 * other faces are skipped and counted. Elements other than vertex and face are walked over.
 */
import type { PlyElement, PlyHeader } from './plyHeader.ts';

export interface BinaryPlyMesh {
  positions: Float32Array;
  indices: Uint32Array;
  /** Faces with fewer than 3 or more than 4 corners. */
  skippedFaces: number;
}

/** Thrown when the body ends before the records the header declares. */
export class PlyBodyTruncated extends Error {}

// Scalar types as small integers, so that the per-value switch stays cheap.
const INT8 = 0,
  UINT8 = 1,
  INT16 = 2,
  UINT16 = 3,
  INT32 = 4,
  UINT32 = 5,
  FLOAT32 = 6,
  FLOAT64 = 7;
const TYPE_CODES: Record<string, number> = {
  char: INT8,
  int8: INT8,
  uchar: UINT8,
  uint8: UINT8,
  short: INT16,
  int16: INT16,
  ushort: UINT16,
  uint16: UINT16,
  int: INT32,
  int32: INT32,
  uint: UINT32,
  uint32: UINT32,
  float: FLOAT32,
  float32: FLOAT32,
  double: FLOAT64,
  float64: FLOAT64,
};
const CODE_SIZES = [1, 1, 2, 2, 4, 4, 4, 8];

function read(view: DataView, offset: number, code: number, little: boolean): number {
  switch (code) {
    case INT8:
      return view.getInt8(offset);
    case UINT8:
      return view.getUint8(offset);
    case INT16:
      return view.getInt16(offset, little);
    case UINT16:
      return view.getUint16(offset, little);
    case INT32:
      return view.getInt32(offset, little);
    case UINT32:
      return view.getUint32(offset, little);
    case FLOAT32:
      return view.getFloat32(offset, little);
    default:
      return view.getFloat64(offset, little);
  }
}

export interface Layout {
  /** Per property: scalar type code, or for a list its count's code and its items'. */
  properties: { name: string; code: number; countCode: number; itemCode: number; list: boolean }[];
  /** Bytes per record when the element has no list, else null. */
  fixedSize: number | null;
}

export function layoutOf(element: PlyElement): Layout {
  const properties = element.properties.map((p) => ({
    name: p.name,
    list: p.type === 'list',
    code: p.type === 'list' ? -1 : TYPE_CODES[p.type],
    countCode: p.type === 'list' ? TYPE_CODES[p.countType!] : -1,
    itemCode: p.type === 'list' ? TYPE_CODES[p.itemType!] : -1,
  }));
  const fixedSize = properties.some((p) => p.list) ? null : properties.reduce((sum, p) => sum + CODE_SIZES[p.code], 0);
  return { properties, fixedSize };
}

export function readBinaryPly(bytes: Uint8Array, header: PlyHeader): BinaryPlyMesh {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const little = header.format === 'binary_little_endian';
  const end = bytes.byteLength;
  let offset = header.headerLength;
  let positions: Float32Array | null = null;
  let indices: Uint32Array | null = null;
  let skippedFaces = 0;

  const need = (bytesNeeded: number) => {
    if (offset + bytesNeeded > end) throw new PlyBodyTruncated(`the data ends ${offset + bytesNeeded - end} bytes early`);
  };
  /** Walks one record of a layout with lists; `onList` sees each list's count and item offset. */
  const walkRecord = (layout: Layout, onList?: (name: string, count: number, itemOffset: number, itemCode: number) => void) => {
    for (const p of layout.properties) {
      if (!p.list) {
        need(CODE_SIZES[p.code]);
        offset += CODE_SIZES[p.code];
        continue;
      }
      need(CODE_SIZES[p.countCode]);
      const count = read(view, offset, p.countCode, little);
      offset += CODE_SIZES[p.countCode];
      if (!(count >= 0)) throw new PlyBodyTruncated(`a list has the count ${count}`);
      need(count * CODE_SIZES[p.itemCode]);
      onList?.(p.name, count, offset, p.itemCode);
      offset += count * CODE_SIZES[p.itemCode];
    }
  };

  for (const element of header.elements) {
    const layout = layoutOf(element);
    if (element.name === 'vertex' && positions === null) {
      positions = new Float32Array(element.count * 3);
      if (layout.fixedSize !== null) {
        // One bounds check for the whole element, then fixed offsets into each record.
        need(layout.fixedSize * element.count);
        readVertexRecords(view, offset, element.count, vertexRecordOf(layout), little, positions, 0);
        offset += layout.fixedSize * element.count;
      } else {
        // Vertices with a list property (rare): walked property by property.
        const axes = axisIndices(layout);
        for (let v = 0; v < element.count; v++) {
          layout.properties.forEach((p, i) => {
            if (p.list) {
              walkRecord({ properties: [p], fixedSize: null });
              return;
            }
            need(CODE_SIZES[p.code]);
            const axis = axes.indexOf(i);
            if (axis >= 0) positions![3 * v + axis] = read(view, offset, p.code, little);
            offset += CODE_SIZES[p.code];
          });
        }
      }
    } else if (element.name === 'face' && indices === null) {
      let out: Uint32Array = new Uint32Array(element.count * 3);
      let length = 0;
      const grow = () => {
        const bigger = new Uint32Array(out.length * 2);
        bigger.set(out);
        out = bigger;
      };
      if (isUsualFaceLayout(layout)) {
        // The usual layout ("property list uchar int|uint vertex_indices" alone): no per-property loop.
        const list = readTriangleList(bytes, view, offset, element.count, layout.properties[0].itemCode, little, out, 0);
        if (list.facesRead < element.count) throw new PlyBodyTruncated(`the data ends in face ${list.facesRead}`);
        out = list.out;
        length = list.length;
        skippedFaces += list.skippedFaces;
        offset = list.offset;
      } else {
        const corners: number[] = [];
        for (let f = 0; f < element.count; f++) {
          corners.length = 0;
          walkRecord(layout, (name, count, itemOffset, itemCode) => {
            if (name !== 'vertex_indices' && name !== 'vertex_index') return;
            for (let k = 0; k < count; k++) corners.push(read(view, itemOffset + k * CODE_SIZES[itemCode], itemCode, little));
          });
          if (corners.length !== 3 && corners.length !== 4) {
            skippedFaces++;
            continue;
          }
          if (length + 6 > out.length) grow();
          out[length++] = corners[0];
          out[length++] = corners[1];
          out[length++] = corners[2];
          if (corners.length === 4) {
            out[length++] = corners[0];
            out[length++] = corners[2];
            out[length++] = corners[3];
          }
        }
      }
      // A copy only when quads or skipped faces changed the length: the usual all-triangle file keeps its array.
      indices = length === out.length ? out : out.slice(0, length);
    } else if (layout.fixedSize !== null) {
      need(layout.fixedSize * element.count);
      offset += layout.fixedSize * element.count;
    } else {
      for (let r = 0; r < element.count; r++) walkRecord(layout);
    }
  }
  if (!positions || !indices) throw new PlyBodyTruncated('the header declares no vertex or no face element');
  return { positions, indices, skippedFaces };
}

/** The axes' property indices in a vertex layout. */
function axisIndices(layout: Layout): number[] {
  return ['x', 'y', 'z'].map((axis) => layout.properties.findIndex((p) => p.name === axis && !p.list));
}

/** Where x, y and z sit in a fixed-size vertex record. */
export interface VertexRecord {
  stride: number;
  axisOffsets: number[];
  axisCodes: number[];
}

export function vertexRecordOf(layout: Layout): VertexRecord {
  const axes = axisIndices(layout);
  return {
    stride: layout.fixedSize!,
    axisOffsets: axes.map((i) => layout.properties.slice(0, i).reduce((sum, p) => sum + CODE_SIZES[p.code], 0)),
    axisCodes: axes.map((i) => layout.properties[i].code),
  };
}

/** `count` fixed-size vertex records from `offset` into positions, from vertex `first` on (the caller checked the bounds). */
export function readVertexRecords(
  view: DataView,
  offset: number,
  count: number,
  record: VertexRecord,
  little: boolean,
  positions: Float32Array,
  first: number,
): void {
  const { stride, axisOffsets, axisCodes } = record;
  const [ox, oy, oz] = axisOffsets;
  if (axisCodes.every((code) => code === FLOAT32)) {
    for (let v = first, o = offset; v < first + count; v++, o += stride) {
      positions[3 * v] = view.getFloat32(o + ox, little);
      positions[3 * v + 1] = view.getFloat32(o + oy, little);
      positions[3 * v + 2] = view.getFloat32(o + oz, little);
    }
  } else {
    for (let v = first, o = offset; v < first + count; v++, o += stride) {
      for (let k = 0; k < 3; k++) positions[3 * v + k] = read(view, o + axisOffsets[k], axisCodes[k], little);
    }
  }
}

/** "property list uchar <int type> vertex_indices" as the face's only property. */
export function isUsualFaceLayout(layout: Layout): boolean {
  const only = layout.properties.length === 1 ? layout.properties[0] : null;
  return only !== null && only.list && (only.name === 'vertex_indices' || only.name === 'vertex_index') && only.countCode === UINT8;
}

/**
 * Faces of the usual layout (a uchar count, then the corners), from `offset`, up to
 * `faceCount` of them or the first record that the bytes end in: triangles appended to `out`
 * from `length` (grown when quads need more room). A function of its own, with no shared
 * variables, so that the loop over millions of faces keeps everything in registers.
 */
export function readTriangleList(
  bytes: Uint8Array,
  view: DataView,
  offset: number,
  faceCount: number,
  itemCode: number,
  little: boolean,
  out: Uint32Array,
  length: number,
): { out: Uint32Array; length: number; offset: number; facesRead: number; skippedFaces: number } {
  const itemSize = CODE_SIZES[itemCode];
  const fast32 = itemCode === INT32 || itemCode === UINT32;
  const end = bytes.length;
  let cursor = offset;
  let skippedFaces = 0;
  let f = 0;
  for (; f < faceCount; f++) {
    if (cursor >= end) break;
    const count = bytes[cursor];
    const o = cursor + 1;
    if (o + count * itemSize > end) break;
    cursor = o + count * itemSize;
    if (count !== 3 && count !== 4) {
      skippedFaces++;
      continue;
    }
    // Room for this face only: a quad check on every face would grow (and then copy) the
    // exact-size array of an all-triangle file at its last face (48 + 24 MB on 2M triangles).
    if (length + (count === 4 ? 6 : 3) > out.length) {
      const bigger = new Uint32Array(out.length * 2 + 6);
      bigger.set(out);
      out = bigger;
    }
    if (fast32) {
      const a = view.getUint32(o, little);
      const c = view.getUint32(o + 8, little);
      out[length] = a;
      out[length + 1] = view.getUint32(o + 4, little);
      out[length + 2] = c;
      length += 3;
      if (count === 4) {
        out[length] = a;
        out[length + 1] = c;
        out[length + 2] = view.getUint32(o + 12, little);
        length += 3;
      }
    } else {
      const a = read(view, o, itemCode, little);
      const c = read(view, o + 2 * itemSize, itemCode, little);
      out[length] = a;
      out[length + 1] = read(view, o + itemSize, itemCode, little);
      out[length + 2] = c;
      length += 3;
      if (count === 4) {
        out[length] = a;
        out[length + 1] = c;
        out[length + 2] = read(view, o + 3 * itemSize, itemCode, little);
        length += 3;
      }
    }
  }
  return { out, length, offset: cursor, facesRead: f, skippedFaces };
}
