/**
 * The cross product (b - a) x (c - a) of triangle t's corners: its normal scaled by twice
 * its area, (0, 0, 0) for a zero-area triangle. The one place this is formed for the face
 * loops that need nothing else of the triangle (face normals, dihedral angles, area checks).
 */
import type { IndexedMesh } from './IndexedMesh.ts';

/** Writes the cross product into `out` (length 3) and returns its squared length. */
export function faceCross(mesh: IndexedMesh, t: number, out: Float64Array): number {
  const { positions, indices } = mesh;
  const a = indices[t * 3] * 3,
    b = indices[t * 3 + 1] * 3,
    c = indices[t * 3 + 2] * 3;
  const abX = positions[b] - positions[a],
    abY = positions[b + 1] - positions[a + 1],
    abZ = positions[b + 2] - positions[a + 2];
  const acX = positions[c] - positions[a],
    acY = positions[c + 1] - positions[a + 1],
    acZ = positions[c + 2] - positions[a + 2];
  const x = abY * acZ - abZ * acY,
    y = abZ * acX - abX * acZ,
    z = abX * acY - abY * acX;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return x * x + y * y + z * z;
}
