/**
 * Mean curvature concentrated on hard edges. After splitCreases the two sides of a crease
 * share no vertex, so the per-vertex tensors see two flat sides and no bend: without this
 * the enhancement would not mark the crease at all. A sharp edge of dihedral angle theta
 * and length |e| is the limit of a rounded strip whose integrated mean curvature is
 * theta |e| / 2 (H = (k1 + k2) / 2), whatever the strip's width. That amount goes to the
 * edge's four vertex copies (two ends, two sides), each divided by its vertex area (a third
 * of its triangles' area), as the discrete mean curvature does. Convex creases are positive.
 *
 * Crease edges are found as pairs of boundary edges of the split mesh that run between the
 * same two positions in opposite directions; true boundaries (holes) have no partner.
 */
import type { IndexedMesh } from './IndexedMesh.ts';

/** Per-vertex mean curvature of the creases (1/model units), or null where the mesh has none. */
export function creaseMeanCurvature(mesh: IndexedMesh): Float32Array | null {
  const { positions, indices } = mesh;
  const vertexCount = positions.length / 3;
  const triangleCount = indices.length / 3;

  // Edges used by one triangle only: the split sides of creases, and true boundaries.
  const edgeUses = new Map<number, number>();
  const edgeKey = (a: number, b: number) => (a < b ? a * vertexCount + b : b * vertexCount + a);
  for (let t = 0; t < indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const key = edgeKey(indices[t + k], indices[t + ((k + 1) % 3)]);
      edgeUses.set(key, (edgeUses.get(key) ?? 0) + 1);
    }
  }
  const positionKey = (v: number) => `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`;
  const boundary = new Map<string, { triangle: number; from: number; to: number }>();
  for (let t = 0; t < triangleCount; t++) {
    for (let k = 0; k < 3; k++) {
      const from = indices[3 * t + k];
      const to = indices[3 * t + ((k + 1) % 3)];
      if (edgeUses.get(edgeKey(from, to)) === 1) boundary.set(`${positionKey(from)}>${positionKey(to)}`, { triangle: t, from, to });
    }
  }

  const integrated = new Float64Array(vertexCount);
  let creaseEdges = 0;
  for (const [key, side] of boundary) {
    const [fromKey, toKey] = key.split('>');
    const other = boundary.get(`${toKey}>${fromKey}`);
    if (!other || other.triangle <= side.triangle) continue; // each pair once
    const n1 = faceNormal(mesh, side.triangle);
    const n2 = faceNormal(mesh, other.triangle);
    if (!n1 || !n2) continue;
    const cosine = Math.max(-1, Math.min(1, n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]));
    const theta = Math.acos(cosine);
    // convex where the other face's centroid lies below this face's plane
    const centroid = faceCentroid(mesh, other.triangle);
    const a = 3 * side.from;
    const height =
      (centroid[0] - positions[a]) * n1[0] + (centroid[1] - positions[a + 1]) * n1[1] + (centroid[2] - positions[a + 2]) * n1[2];
    const sign = height < 0 ? 1 : -1;
    const b = 3 * side.to;
    const length = Math.hypot(positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]);
    const share = (sign * theta * length) / 8; // theta |e| / 2 over four vertex copies
    for (const v of [side.from, side.to, other.from, other.to]) integrated[v] += share;
    creaseEdges++;
  }
  if (creaseEdges === 0) return null;

  const area = new Float64Array(vertexCount);
  for (let t = 0; t < triangleCount; t++) {
    const normal = faceNormalRaw(mesh, t);
    const third = Math.hypot(normal[0], normal[1], normal[2]) / 6;
    for (let k = 0; k < 3; k++) area[indices[3 * t + k]] += third;
  }
  const curvature = new Float32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) if (integrated[v] !== 0 && area[v] > 0) curvature[v] = integrated[v] / area[v];
  return curvature;
}

function faceNormalRaw(mesh: IndexedMesh, triangle: number): [number, number, number] {
  const { positions: p, indices } = mesh;
  const a = 3 * indices[3 * triangle],
    b = 3 * indices[3 * triangle + 1],
    c = 3 * indices[3 * triangle + 2];
  const ux = p[b] - p[a],
    uy = p[b + 1] - p[a + 1],
    uz = p[b + 2] - p[a + 2];
  const vx = p[c] - p[a],
    vy = p[c + 1] - p[a + 1],
    vz = p[c + 2] - p[a + 2];
  return [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
}

function faceNormal(mesh: IndexedMesh, triangle: number): [number, number, number] | null {
  const n = faceNormalRaw(mesh, triangle);
  const length = Math.hypot(n[0], n[1], n[2]);
  return length > 0 ? [n[0] / length, n[1] / length, n[2] / length] : null;
}

function faceCentroid(mesh: IndexedMesh, triangle: number): [number, number, number] {
  const { positions: p, indices } = mesh;
  const centroid: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    const v = 3 * indices[3 * triangle + k];
    centroid[0] += p[v] / 3;
    centroid[1] += p[v + 1] / 3;
    centroid[2] += p[v + 2] / 3;
  }
  return centroid;
}
