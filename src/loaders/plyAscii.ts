/** An ASCII PLY body, read by three's PLYLoader: its text parsing serves files small enough for it. */
import type { BufferGeometry } from 'three';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { formatCount } from './limits.ts';
import { messageOf, toFloat32, toUint32 } from './rawMesh.ts';

/** An ASCII body through three's PLYLoader (its text parsing; the files are small enough for it). */
export function readAsciiPly(
  buffer: ArrayBuffer,
  declared: string,
  vertexCount: number,
  faceCount: number,
): { positions: Float32Array; indices: Uint32Array; skippedFaces: number } {
  let geometry: BufferGeometry;
  try {
    geometry = new PLYLoader().parse(buffer);
  } catch (error) {
    throw new ModelLoadProblem(`${declared}, but reading them failed (${messageOf(error)}): the file is truncated or corrupt`);
  }
  const position = geometry.getAttribute('position');
  if (!position || position.count !== vertexCount) {
    throw new ModelLoadProblem(
      `${declared}, but ${formatCount(position?.count ?? 0)} vertices could be read: the file is truncated or corrupt`,
    );
  }
  const index = geometry.getIndex();
  const triangles = index ? index.count / 3 : 0;
  // PLYLoader does not say which faces it skipped; fewer triangles than faces means some were.
  const skippedFaces = triangles > 0 && triangles < faceCount ? faceCount - triangles : 0;
  return { positions: toFloat32(position.array), indices: index ? toUint32(index.array) : new Uint32Array(0), skippedFaces };
}
