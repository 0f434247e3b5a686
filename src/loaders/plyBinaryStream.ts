/**
 * A binary PLY body read from a File (a Blob) through one small buffer (blobReader.ts), so
 * that the whole file is never in memory beside the arrays it is read into: on a 2M-triangle
 * PLY the file is 38 MB and its arrays 36 MB (issue 14). Records cut by the buffer's end are
 * read again once the buffer has moved on.
 * Only layouts whose records can be cut between without a per-property walk: fixed-size
 * vertices, faces of the usual layout alone (plyBinary.ts's fast paths) and fixed-size other
 * elements. For the rest, null: the caller reads the whole file.
 */
import type { PlyHeader } from './plyHeader.ts';
import {
  isUsualFaceLayout,
  layoutOf,
  PlyBodyTruncated,
  readTriangleList,
  readVertexRecords,
  vertexRecordOf,
  type BinaryPlyMesh,
} from './plyBinary.ts';
import { BlobReader } from './blobReader.ts';

/** The buffer's size: reads of this size cost nothing to start, and it is small beside a big file. */
export const PIECE_BYTES = 4 * 1024 * 1024;

/** @param pieceBytes the buffer's size; it must hold the largest record (a face of 255 doubles is 2041 bytes). */
export async function readBinaryPlyPieces(blob: Blob, header: PlyHeader, pieceBytes = PIECE_BYTES): Promise<BinaryPlyMesh | null> {
  const layouts = header.elements.map(layoutOf);
  const vertexAt = header.elements.findIndex((e) => e.name === 'vertex');
  const faceAt = header.elements.findIndex((e) => e.name === 'face');
  const readable = layouts.every((layout, i) => layout.fixedSize !== null || (i === faceAt && isUsualFaceLayout(layout)));
  if (header.format === 'ascii' || vertexAt < 0 || faceAt < 0 || !readable) return null;
  const little = header.format === 'binary_little_endian';
  const reader = new BlobReader(blob, header.headerLength, pieceBytes);
  try {
    let positions: Float32Array | null = null;
    let indices: Uint32Array | null = null;
    let skippedFaces = 0;
    for (let e = 0; e < header.elements.length; e++) {
      const { count } = header.elements[e];
      const layout = layouts[e];
      if (e === vertexAt) {
        const record = vertexRecordOf(layout);
        positions = new Float32Array(count * 3);
        for (let first = 0; first < count;) {
          const bytes = await reader.window();
          const records = Math.min(count - first, Math.floor(bytes.length / record.stride));
          if (records === 0) throw new PlyBodyTruncated(`the data ends in vertex ${first}`);
          readVertexRecords(new DataView(bytes.buffer, 0, bytes.length), 0, records, record, little, positions, first);
          reader.advance(records * record.stride);
          first += records;
        }
      } else if (e === faceAt) {
        let out: Uint32Array = new Uint32Array(count * 3);
        let length = 0;
        const itemCode = layout.properties[0].itemCode;
        for (let facesRead = 0; facesRead < count;) {
          const bytes = await reader.window();
          const list = readTriangleList(
            bytes,
            new DataView(bytes.buffer, 0, bytes.length),
            0,
            count - facesRead,
            itemCode,
            little,
            out,
            length,
          );
          // A face is far smaller than the buffer: none read means the file ended.
          if (list.facesRead === 0) throw new PlyBodyTruncated(`the data ends in face ${facesRead}`);
          ({ out, length } = list);
          skippedFaces += list.skippedFaces;
          facesRead += list.facesRead;
          reader.advance(list.offset);
        }
        indices = length === out.length ? out : out.slice(0, length);
      } else {
        reader.advance(layout.fixedSize! * count);
        if (reader.position > blob.size) throw new PlyBodyTruncated(`the data ends ${reader.position - blob.size} bytes early`);
      }
    }
    return { positions: positions!, indices: indices!, skippedFaces };
  } finally {
    reader.close();
  }
}
