/**
 * A triangle soup of an indexed mesh, each corner carrying the id of its triangle: WebGL2
 * has no gl_PrimitiveID, so measure('triangle') draws this copy with the id as a flat
 * attribute. Ids below 2^24 are exact in float32.
 */
export interface TriangleSoup {
  /** xyz per corner, three corners per triangle. */
  positions: Float32Array;
  /** The triangle's index in the mesh, per corner. */
  triangleIds: Float32Array;
}

export const MAX_EXACT_TRIANGLE_ID = 2 ** 24;

export function deindexTriangles(positions: Float32Array, indices: Uint32Array): TriangleSoup {
  const triangleCount = Math.floor(indices.length / 3);
  if (triangleCount > MAX_EXACT_TRIANGLE_ID)
    throw new Error(`${triangleCount} triangles: ids above 2^24 are not exact in a float attribute`);
  const soup = new Float32Array(triangleCount * 9);
  const ids = new Float32Array(triangleCount * 3);
  for (let t = 0; t < triangleCount; t++) {
    for (let corner = 0; corner < 3; corner++) {
      const vertex = indices[3 * t + corner];
      const out = 9 * t + 3 * corner;
      soup[out] = positions[3 * vertex];
      soup[out + 1] = positions[3 * vertex + 1];
      soup[out + 2] = positions[3 * vertex + 2];
      ids[3 * t + corner] = t;
    }
  }
  return { positions: soup, triangleIds: ids };
}
