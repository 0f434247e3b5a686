/**
 * The per-vertex curvature tensor exactly as src/geometry/vertexCurvature.ts computed it
 * before it was rewritten for speed (commit b7dbb8d): tuples per vertex and face, no
 * shared work. Kept as the straightforward reference the fast version is compared with.
 */
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';

interface VertexCurvatureTensor {
  /** Mean curvature (k1 + k2) / 2 per vertex, in 1/model units. */
  meanCurvature: Float32Array;
  /** Gaussian curvature k1 k2 per vertex. */
  gaussianCurvature: Float32Array;
}

type Vec3 = [number, number, number];

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
function normalize(a: Vec3): Vec3 {
  const length = Math.hypot(a[0], a[1], a[2]);
  return length > 0 ? scale(a, 1 / length) : [0, 0, 0];
}

/** Rodrigues rotation of w about from x to by the angle between them. */
function rotateVector(w: Vec3, from: Vec3, to: Vec3, cosine: number): Vec3 {
  const axis = cross(from, to);
  const sine = Math.hypot(axis[0], axis[1], axis[2]);
  if (sine < 1e-12) return w;
  const k = scale(axis, 1 / sine);
  const kxw = cross(k, w);
  const kdw = dot(k, w);
  return [
    w[0] * cosine + kxw[0] * sine + k[0] * kdw * (1 - cosine),
    w[1] * cosine + kxw[1] * sine + k[1] * kdw * (1 - cosine),
    w[2] * cosine + kxw[2] * sine + k[2] * kdw * (1 - cosine),
  ];
}

/** Solves the 3x3 symmetric system by Cramer's rule; null when singular. */
function solve3(m: number[], r: number[]): Vec3 | null {
  const [a, b, c, d, e, f, g, h, i] = m;
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  if (!(Math.abs(det) > 1e-300)) return null;
  const x = (r[0] * (e * i - f * h) - b * (r[1] * i - f * r[2]) + c * (r[1] * h - e * r[2])) / det;
  const y = (a * (r[1] * i - f * r[2]) - r[0] * (d * i - f * g) + c * (d * r[2] - r[1] * g)) / det;
  const z = (a * (e * r[2] - r[1] * h) - b * (d * r[2] - r[1] * g) + r[0] * (d * h - e * g)) / det;
  return [x, y, z];
}

export function referenceVertexCurvature(mesh: IndexedMesh, vertexNormals: Float32Array): VertexCurvatureTensor {
  const { positions, indices } = mesh;
  const vertexCount = positions.length / 3;
  const position = (i: number): Vec3 => [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
  const normal = (i: number): Vec3 => [vertexNormals[3 * i], vertexNormals[3 * i + 1], vertexNormals[3 * i + 2]];

  // Per-vertex tangent frame (up, vp) and accumulated tensor [e f g] and weight.
  const frameU = new Float64Array(vertexCount * 3);
  const frameV = new Float64Array(vertexCount * 3);
  for (let i = 0; i < vertexCount; i++) {
    const n = normal(i);
    const helper: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const u = normalize(cross(helper, n));
    const v = cross(n, u);
    frameU.set(u, 3 * i);
    frameV.set(v, 3 * i);
  }
  const tensor = new Float64Array(vertexCount * 3);
  const weight = new Float64Array(vertexCount);

  for (let t = 0; t < indices.length; t += 3) {
    const corner = [indices[t], indices[t + 1], indices[t + 2]];
    const p = corner.map(position);
    const n = corner.map(normal);
    const edges = [sub(p[2], p[1]), sub(p[0], p[2]), sub(p[1], p[0])];
    const faceNormalRaw = cross(edges[0], edges[1]);
    const doubleArea = Math.hypot(...faceNormalRaw);
    if (!(doubleArea > 0)) continue;
    const faceNormal = scale(faceNormalRaw, 1 / doubleArea);
    const tangent = normalize(edges[0]);
    const bitangent = cross(faceNormal, tangent);
    // Least squares for II = [[e, f], [f, g]] in the face frame.
    const m = [0, 0, 0, 0, 0, 0, 0, 0, 0];
    const r = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      const edge = edges[k];
      const u = dot(edge, tangent);
      const v = dot(edge, bitangent);
      const dn = sub(n[(k + 2) % 3], n[(k + 1) % 3]); // edge k runs from corner k+1 to k+2
      const dnu = dot(dn, tangent);
      const dnv = dot(dn, bitangent);
      // rows: (u, v, 0) . (e, f, g) = dnu ; (0, u, v) . (e, f, g) = dnv
      m[0] += u * u;
      m[1] += u * v;
      m[4] += u * u + v * v;
      m[5] += u * v;
      m[8] += v * v;
      r[0] += u * dnu;
      r[1] += v * dnu + u * dnv;
      r[2] += v * dnv;
    }
    m[3] = m[1];
    m[7] = m[5];
    const fit = solve3(m, r);
    if (!fit) continue;
    const [e, f, g] = fit;
    const cornerWeight = doubleArea / 6;
    for (let k = 0; k < 3; k++) {
      const vertex = corner[k];
      const vu: Vec3 = [frameU[3 * vertex], frameU[3 * vertex + 1], frameU[3 * vertex + 2]];
      const vv: Vec3 = [frameV[3 * vertex], frameV[3 * vertex + 1], frameV[3 * vertex + 2]];
      // The vertex frame, turned into the face plane, in face coordinates.
      const cosine = dot(n[k], faceNormal);
      const ru = rotateVector(vu, n[k], faceNormal, cosine);
      const rv = rotateVector(vv, n[k], faceNormal, cosine);
      const u1 = dot(ru, tangent);
      const v1 = dot(ru, bitangent);
      const u2 = dot(rv, tangent);
      const v2 = dot(rv, bitangent);
      tensor[3 * vertex] += cornerWeight * (e * u1 * u1 + 2 * f * u1 * v1 + g * v1 * v1);
      tensor[3 * vertex + 1] += cornerWeight * (e * u1 * u2 + f * (u1 * v2 + v1 * u2) + g * v1 * v2);
      tensor[3 * vertex + 2] += cornerWeight * (e * u2 * u2 + 2 * f * u2 * v2 + g * v2 * v2);
      weight[vertex] += cornerWeight;
    }
  }

  const meanCurvature = new Float32Array(vertexCount);
  const gaussianCurvature = new Float32Array(vertexCount);
  for (let i = 0; i < vertexCount; i++) {
    if (!(weight[i] > 0)) continue; // isolated or all-degenerate: flat
    const e = tensor[3 * i] / weight[i];
    const f = tensor[3 * i + 1] / weight[i];
    const g = tensor[3 * i + 2] / weight[i];
    meanCurvature[i] = (e + g) / 2;
    gaussianCurvature[i] = e * g - f * f;
  }
  return { meanCurvature, gaussianCurvature };
}
