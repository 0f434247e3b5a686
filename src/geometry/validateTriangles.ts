/**
 * Checks a triangle mesh from outside before it goes to welding: finite coordinates,
 * indices in range, at least one triangle and at least one that is not degenerate.
 * Returns a sentence saying what is wrong (for a user), or null when the mesh is usable.
 */

export interface TriangleCheck {
  problem: string | null;
  triangleCount: number;
  /** Triangles with a repeated corner index or (numerically) zero area. */
  degenerateCount: number;
}

/**
 * @param positions xyz triples.
 * @param indices triangle index triples, or null for a triangle soup.
 */
export function validateTriangles(positions: Float32Array, indices: Uint32Array | null): TriangleCheck {
  const vertexCount = Math.floor(positions.length / 3);
  const fail = (problem: string, triangleCount = 0): TriangleCheck => ({ problem, triangleCount, degenerateCount: 0 });
  if (positions.length % 3 !== 0) return fail(`it has ${positions.length} coordinates, not a multiple of 3`);
  if (vertexCount === 0) return fail('it has no vertices');
  for (let i = 0; i < positions.length; i++) {
    const value = positions[i];
    if (!Number.isFinite(value)) {
      return fail(`vertex ${formatCount(Math.floor(i / 3) + 1)} has a coordinate that is ${value} (not a finite number)`);
    }
  }
  const cornerCount = indices ? indices.length : vertexCount - (vertexCount % 3);
  if (indices && indices.length % 3 !== 0) return fail(`it has ${indices.length} face indices, not a multiple of 3`);
  const triangleCount = cornerCount / 3;
  if (triangleCount === 0) return fail('it has no faces (0 triangles)');
  if (indices) {
    for (let i = 0; i < indices.length; i++) {
      if (indices[i] >= vertexCount) {
        return fail(
          `face ${formatCount(Math.floor(i / 3) + 1)} refers to vertex ${formatCount(indices[i] + 1)}, but there are only ${formatCount(vertexCount)} vertices`,
          triangleCount,
        );
      }
    }
  }

  // Degenerate: repeated corner or area below a tiny fraction of the bounding box.
  let minX = Infinity,
    minY = Infinity,
    minZ = Infinity,
    maxX = -Infinity,
    maxY = -Infinity,
    maxZ = -Infinity;
  for (let v = 0; v < vertexCount; v++) {
    const x = positions[3 * v],
      y = positions[3 * v + 1],
      z = positions[3 * v + 2];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  const diagonalSquared = (maxX - minX) ** 2 + (maxY - minY) ** 2 + (maxZ - minZ) ** 2;
  // |cross|^2 = (2 area)^2; compare with (1e-12 diagonal^2)^2.
  const threshold = (1e-12 * diagonalSquared) ** 2;
  let degenerateCount = 0;
  for (let t = 0; t < triangleCount; t++) {
    const a = indices ? indices[3 * t] : 3 * t;
    const b = indices ? indices[3 * t + 1] : 3 * t + 1;
    const c = indices ? indices[3 * t + 2] : 3 * t + 2;
    if (a === b || b === c || a === c) {
      degenerateCount++;
      continue;
    }
    const ux = positions[3 * b] - positions[3 * a],
      uy = positions[3 * b + 1] - positions[3 * a + 1],
      uz = positions[3 * b + 2] - positions[3 * a + 2];
    const vx = positions[3 * c] - positions[3 * a],
      vy = positions[3 * c + 1] - positions[3 * a + 1],
      vz = positions[3 * c + 2] - positions[3 * a + 2];
    const cx = uy * vz - uz * vy,
      cy = uz * vx - ux * vz,
      cz = ux * vy - uy * vx;
    if (!(cx * cx + cy * cy + cz * cz > threshold) || diagonalSquared === 0) degenerateCount++;
  }
  if (degenerateCount === triangleCount) {
    return {
      problem: `all ${formatCount(triangleCount)} of its faces are degenerate (zero area), so there is no surface to shade`,
      triangleCount,
      degenerateCount,
    };
  }
  return { problem: null, triangleCount, degenerateCount };
}

function formatCount(count: number): string {
  return count.toLocaleString('en-US');
}
