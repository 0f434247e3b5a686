/**
 * Displacement noise for the report's noisy surfaces (issue 24, point 5): each vertex moves
 * along its area-weighted normal by amplitude x a seeded uniform value in [-1, 1]. Pure and
 * deterministic: the same mesh, amplitude and seed give the same positions.
 */

/** mulberry32: a small seeded generator of uniform values in [0, 1). */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Area-weighted vertex normals of an indexed triangle mesh, unit length (zero where undefined). */
export function areaWeightedNormals(positions: Float32Array, indices: Uint32Array): Float32Array {
  const normals = new Float32Array(positions.length);
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [3 * indices[t], 3 * indices[t + 1], 3 * indices[t + 2]];
    const [ux, uy, uz] = [positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]];
    const [vx, vy, vz] = [positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]];
    const [nx, ny, nz] = [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
    for (const v of [a, b, c]) {
      normals[v] += nx;
      normals[v + 1] += ny;
      normals[v + 2] += nz;
    }
  }
  for (let v = 0; v < normals.length; v += 3) {
    const length = Math.hypot(normals[v], normals[v + 1], normals[v + 2]);
    if (length > 0) for (let k = 0; k < 3; k++) normals[v + k] /= length;
  }
  return normals;
}

/** The positions displaced along the normals by `amplitude` (model units) x uniform noise in [-1, 1]. */
export function displaceAlongNormals(positions: Float32Array, indices: Uint32Array, amplitude: number, seed: number): Float32Array {
  const normals = areaWeightedNormals(positions, indices);
  const random = seededRandom(seed);
  const displaced = new Float32Array(positions.length);
  for (let v = 0; v < positions.length; v += 3) {
    const offset = amplitude * (2 * random() - 1);
    for (let k = 0; k < 3; k++) displaced[v + k] = positions[v + k] + offset * normals[v + k];
  }
  return displaced;
}
