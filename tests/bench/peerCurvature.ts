/**
 * The bench's peer baseline: the per-vertex curvature of three.js's
 * `webgl_materials_curvature` example, written from the description in issue 11 (not from
 * three's code):
 *   - a string-keyed neighbour dictionary over a non-indexed triangle soup (a position's
 *     key is its coordinates as text, so coincident corners of the soup meet);
 *   - per vertex, the average over its neighbours of n . (normalised edge to the neighbour);
 *   - one smoothing pass: each value averaged with its neighbours' values;
 *   - min/max normalisation to [0, 1].
 * Where the description leaves a choice, the faster one is taken, so the ratio against it
 * is not flattered: Map and Set rather than plain objects, and the curvature computed once
 * per distinct position (not once per soup corner).
 */

/**
 * @param soupPositions xyz per corner of a non-indexed triangle soup.
 * @param soupNormals xyz unit normal per corner (the same at corners that coincide).
 * @returns the normalised curvature per corner, in [0, 1].
 */
export function peerCurvature(soupPositions: Float32Array, soupNormals: Float32Array): Float32Array {
  const cornerCount = soupPositions.length / 3;
  const keys: string[] = new Array(cornerCount);
  for (let i = 0; i < cornerCount; i++) keys[i] = `${soupPositions[3 * i]},${soupPositions[3 * i + 1]},${soupPositions[3 * i + 2]}`;

  // position key -> the keys it shares a triangle with, and one corner that has it
  const neighbours = new Map<string, Set<string>>();
  const cornerOf = new Map<string, number>();
  for (let t = 0; t + 2 < cornerCount; t += 3) {
    for (let k = 0; k < 3; k++) {
      const key = keys[t + k];
      let set = neighbours.get(key);
      if (set === undefined) {
        set = new Set();
        neighbours.set(key, set);
        cornerOf.set(key, t + k);
      }
      set.add(keys[t + ((k + 1) % 3)]);
      set.add(keys[t + ((k + 2) % 3)]);
    }
  }

  // mean of n . normalize(q - p) over the neighbours q of p
  const curvature = new Map<string, number>();
  for (const [key, set] of neighbours) {
    const i = cornerOf.get(key)!;
    const px = soupPositions[3 * i],
      py = soupPositions[3 * i + 1],
      pz = soupPositions[3 * i + 2];
    const nx = soupNormals[3 * i],
      ny = soupNormals[3 * i + 1],
      nz = soupNormals[3 * i + 2];
    let sum = 0;
    let count = 0;
    for (const other of set) {
      if (other === key) continue; // a degenerate triangle names its own position
      const j = cornerOf.get(other)!;
      const dx = soupPositions[3 * j] - px,
        dy = soupPositions[3 * j + 1] - py,
        dz = soupPositions[3 * j + 2] - pz;
      const length = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (length > 0) {
        sum += (nx * dx + ny * dy + nz * dz) / length;
        count++;
      }
    }
    curvature.set(key, count > 0 ? sum / count : 0);
  }

  // one smoothing pass: the value averaged with the neighbours' values
  const smoothed = new Map<string, number>();
  for (const [key, set] of neighbours) {
    let sum = curvature.get(key)!;
    let count = 1;
    for (const other of set) {
      if (other === key) continue;
      sum += curvature.get(other)!;
      count++;
    }
    smoothed.set(key, sum / count);
  }

  let min = Infinity;
  let max = -Infinity;
  for (const value of smoothed.values()) {
    if (value < min) min = value;
    if (value > max) max = value;
  }
  const range = max > min ? max - min : 1;
  const result = new Float32Array(cornerCount);
  for (let i = 0; i < cornerCount; i++) result[i] = (smoothed.get(keys[i])! - min) / range;
  return result;
}
