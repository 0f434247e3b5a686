/**
 * Per-vertex curvature tensor after Rusinkiewicz, "Estimating curvatures and their
 * derivatives on triangle meshes" (3DPVT 2004).
 *
 * Per face, the second fundamental form II (2x2, symmetric) is fitted by least squares to
 * the change of the vertex normals along the three edges: II [e.t, e.b] = [dn.t, dn.b]
 * (six equations, three unknowns). Each face's tensor is re-expressed in the tangent frame
 * of its vertices (the face frame rotated onto the vertex's tangent plane) and averaged
 * with a third of the face area as weight. The mean curvature is half the trace, positive
 * where the surface bends away from its normal (a sphere of radius R gives 1/R).
 *
 * Written for speed (the Worker runs it on every load and every sigma change): flat typed
 * arrays, no tuples, everything of a face computed once. The straightforward version it
 * replaced is kept as tests/unit/referenceVertexCurvature.ts, and the unit tests hold the
 * two together.
 */
import type { IndexedMesh } from './IndexedMesh.ts';

export interface VertexCurvatureTensor {
  /** Mean curvature (k1 + k2) / 2 per vertex, in 1/model units. */
  meanCurvature: Float32Array;
  /** Gaussian curvature k1 k2 per vertex. */
  gaussianCurvature: Float32Array;
}

/** Below this |det| the face's 3x3 normal equations count as singular and the face is skipped. */
export const SINGULAR_DETERMINANT = 1e-300;
/** Below this sine the vertex normal and the face normal count as parallel: no rotation. */
const PARALLEL_SINE = 1e-12;

export function checkNormalField(mesh: IndexedMesh, normals: Float32Array, name: string): void {
  if (normals.length !== mesh.positions.length) {
    throw new RangeError(
      `${name}: a normal field has ${normals.length} values, the mesh has ${mesh.positions.length} position values (one xyz normal per vertex is needed)`,
    );
  }
}

/**
 * Per-vertex tangent frame (u, v) of a normal field, 6 values per vertex: u = the unit
 * vector of helper x n, v = n x u, with helper the x axis unless n is near it.
 */
function vertexFrames(normals: Float32Array, vertexCount: number): Float64Array {
  const frames = new Float64Array(vertexCount * 6);
  for (let i = 0; i < vertexCount; i++) {
    const nx = normals[3 * i],
      ny = normals[3 * i + 1],
      nz = normals[3 * i + 2];
    // helper x n with helper (1,0,0) or (0,1,0)
    let ux: number, uy: number, uz: number;
    if (Math.abs(nx) < 0.9) {
      ux = 0;
      uy = -nz;
      uz = ny;
    } else {
      ux = nz;
      uy = 0;
      uz = -nx;
    }
    const length = Math.sqrt(ux * ux + uy * uy + uz * uz);
    if (length > 0) {
      const s = 1 / length;
      ux *= s;
      uy *= s;
      uz *= s;
    } else {
      ux = 0;
      uy = 0;
      uz = 0;
    }
    const o = 6 * i;
    frames[o] = ux;
    frames[o + 1] = uy;
    frames[o + 2] = uz;
    frames[o + 3] = ny * uz - nz * uy;
    frames[o + 4] = nz * ux - nx * uz;
    frames[o + 5] = nx * uy - ny * ux;
  }
  return frames;
}

export function computeVertexCurvature(mesh: IndexedMesh, vertexNormals: Float32Array): VertexCurvatureTensor {
  checkNormalField(mesh, vertexNormals, 'computeVertexCurvature');
  const { positions, indices } = mesh;
  const vertexCount = positions.length / 3;
  const n = vertexNormals;
  const frames = vertexFrames(n, vertexCount);
  // accumulated tensor [e f g] in each vertex frame, and its weight
  const tensor = new Float64Array(vertexCount * 3);
  const weight = new Float64Array(vertexCount);
  const corners = new Uint32Array(3);

  for (let t = 0; t + 2 < indices.length; t += 3) {
    const i0 = indices[t],
      i1 = indices[t + 1],
      i2 = indices[t + 2];
    corners[0] = i0;
    corners[1] = i1;
    corners[2] = i2;
    const a = 3 * i0,
      b = 3 * i1,
      c = 3 * i2;
    // edges: 0 = p2 - p1, 1 = p0 - p2, 2 = p1 - p0 (edge k runs from corner k+1 to k+2)
    const e0x = positions[c] - positions[b],
      e0y = positions[c + 1] - positions[b + 1],
      e0z = positions[c + 2] - positions[b + 2];
    const e1x = positions[a] - positions[c],
      e1y = positions[a + 1] - positions[c + 1],
      e1z = positions[a + 2] - positions[c + 2];
    const e2x = positions[b] - positions[a],
      e2y = positions[b + 1] - positions[a + 1],
      e2z = positions[b + 2] - positions[a + 2];
    let fx = e0y * e1z - e0z * e1y,
      fy = e0z * e1x - e0x * e1z,
      fz = e0x * e1y - e0y * e1x;
    const doubleArea = Math.sqrt(fx * fx + fy * fy + fz * fz);
    if (!(doubleArea > 0)) continue;
    const inverseArea = 1 / doubleArea;
    fx *= inverseArea;
    fy *= inverseArea;
    fz *= inverseArea;
    const inverseEdge = 1 / Math.sqrt(e0x * e0x + e0y * e0y + e0z * e0z);
    const tx = e0x * inverseEdge,
      ty = e0y * inverseEdge,
      tz = e0z * inverseEdge;
    const bx = fy * tz - fz * ty,
      by = fz * tx - fx * tz,
      bz = fx * ty - fy * tx;

    const u0 = e0x * tx + e0y * ty + e0z * tz,
      v0 = e0x * bx + e0y * by + e0z * bz;
    const u1 = e1x * tx + e1y * ty + e1z * tz,
      v1 = e1x * bx + e1y * by + e1z * bz;
    const u2 = e2x * tx + e2y * ty + e2z * tz,
      v2 = e2x * bx + e2y * by + e2z * bz;
    // normal changes along the edges, in the face frame
    const d0x = n[c] - n[b],
      d0y = n[c + 1] - n[b + 1],
      d0z = n[c + 2] - n[b + 2];
    const d1x = n[a] - n[c],
      d1y = n[a + 1] - n[c + 1],
      d1z = n[a + 2] - n[c + 2];
    const d2x = n[b] - n[a],
      d2y = n[b + 1] - n[a + 1],
      d2z = n[b + 2] - n[a + 2];
    const du0 = d0x * tx + d0y * ty + d0z * tz,
      dv0 = d0x * bx + d0y * by + d0z * bz;
    const du1 = d1x * tx + d1y * ty + d1z * tz,
      dv1 = d1x * bx + d1y * by + d1z * bz;
    const du2 = d2x * tx + d2y * ty + d2z * tz,
      dv2 = d2x * bx + d2y * by + d2z * bz;
    // Least squares for II = [[e, f], [f, g]]: rows (u, v, 0).(e, f, g) = du, (0, u, v).(e, f, g) = dv
    const m0 = u0 * u0 + u1 * u1 + u2 * u2;
    const m1 = u0 * v0 + u1 * v1 + u2 * v2;
    const m4 = u0 * u0 + v0 * v0 + (u1 * u1 + v1 * v1) + (u2 * u2 + v2 * v2);
    const m8 = v0 * v0 + v1 * v1 + v2 * v2;
    const r0 = u0 * du0 + u1 * du1 + u2 * du2;
    const r1 = v0 * du0 + u0 * dv0 + (v1 * du1 + u1 * dv1) + (v2 * du2 + u2 * dv2);
    const r2 = v0 * dv0 + v1 * dv1 + v2 * dv2;
    // Cramer's rule on [[m0 m1 0] [m1 m4 m1] [0 m1 m8]]
    const det = m0 * (m4 * m8 - m1 * m1) - m1 * (m1 * m8);
    if (!(Math.abs(det) > SINGULAR_DETERMINANT)) continue;
    const e = (r0 * (m4 * m8 - m1 * m1) - m1 * (r1 * m8 - m1 * r2)) / det;
    const f = (m0 * (r1 * m8 - m1 * r2) - r0 * (m1 * m8)) / det;
    const g = (m0 * (m4 * r2 - r1 * m1) - m1 * (m1 * r2) + r0 * (m1 * m1)) / det;

    const cornerWeight = doubleArea / 6;
    for (let k = 0; k < 3; k++) {
      const vertex = corners[k];
      const nx = n[3 * vertex],
        ny = n[3 * vertex + 1],
        nz = n[3 * vertex + 2];
      const o = 6 * vertex;
      let pux = frames[o],
        puy = frames[o + 1],
        puz = frames[o + 2];
      let pvx = frames[o + 3],
        pvy = frames[o + 4],
        pvz = frames[o + 5];
      // Rodrigues rotation of the vertex frame about n x faceNormal, from n to the face normal
      const cosine = nx * fx + ny * fy + nz * fz;
      let ax = ny * fz - nz * fy,
        ay = nz * fx - nx * fz,
        az = nx * fy - ny * fx;
      const sine = Math.sqrt(ax * ax + ay * ay + az * az);
      if (!(sine < PARALLEL_SINE)) {
        const s = 1 / sine;
        ax *= s;
        ay *= s;
        az *= s;
        const versine = 1 - cosine;
        let along = ax * pux + ay * puy + az * puz;
        let cx = ay * puz - az * puy,
          cy = az * pux - ax * puz,
          cz = ax * puy - ay * pux;
        pux = pux * cosine + cx * sine + ax * along * versine;
        puy = puy * cosine + cy * sine + ay * along * versine;
        puz = puz * cosine + cz * sine + az * along * versine;
        along = ax * pvx + ay * pvy + az * pvz;
        cx = ay * pvz - az * pvy;
        cy = az * pvx - ax * pvz;
        cz = ax * pvy - ay * pvx;
        pvx = pvx * cosine + cx * sine + ax * along * versine;
        pvy = pvy * cosine + cy * sine + ay * along * versine;
        pvz = pvz * cosine + cz * sine + az * along * versine;
      }
      // the rotated vertex frame in face coordinates
      const uu = pux * tx + puy * ty + puz * tz,
        uv = pux * bx + puy * by + puz * bz;
      const vu = pvx * tx + pvy * ty + pvz * tz,
        vv = pvx * bx + pvy * by + pvz * bz;
      const q = 3 * vertex;
      tensor[q] += cornerWeight * (e * uu * uu + 2 * f * uu * uv + g * uv * uv);
      tensor[q + 1] += cornerWeight * (e * uu * vu + f * (uu * vv + uv * vu) + g * uv * vv);
      tensor[q + 2] += cornerWeight * (e * vu * vu + 2 * f * vu * vv + g * vv * vv);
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
