/**
 * Mean curvature per vertex only, fast: the half trace of the tensor of vertexCurvature.ts,
 * which needs no vertex frames, and is linear in the normal field, so each face's geometry
 * is reduced once to coefficients that any field is then applied to. The Worker keeps the
 * operator per mesh and applies it on every sigma and lambda change.
 */
import type { IndexedMesh } from './IndexedMesh.ts';
import { checkNormalField, SINGULAR_DETERMINANT } from './vertexCurvature.ts';
import { releaseBuffers } from './releaseBuffers.ts';

/**
 * The geometry of face t for the mean curvature: writes G_0, G_1, G_2 (xyz each) at
 * out[offset..offset+8] such that the face's cornerWeight * (e + g) / 2, for any normal
 * field, is n_0 . G_0 + n_1 . G_1 + n_2 . G_2, and returns cornerWeight (a third of the
 * area). Degenerate and singular faces (skipped by computeVertexCurvature too) give 0 and
 * write nothing.
 */
function faceMeanCurvatureGradients(positions: Float32Array, indices: Uint32Array, t: number, out: Float64Array, offset: number): number {
  const a = 3 * indices[t],
    b = 3 * indices[t + 1],
    c = 3 * indices[t + 2];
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
  if (!(doubleArea > 0)) return 0;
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
  const m0 = u0 * u0 + u1 * u1 + u2 * u2;
  const m1 = u0 * v0 + u1 * v1 + u2 * v2;
  const m4 = u0 * u0 + v0 * v0 + (u1 * u1 + v1 * v1) + (u2 * u2 + v2 * v2);
  const m8 = v0 * v0 + v1 * v1 + v2 * v2;
  const det = m0 * (m4 * m8 - m1 * m1) - m1 * (m1 * m8);
  if (!(Math.abs(det) > SINGULAR_DETERMINANT)) return 0;
  // e + g = s . (r0, r1, r2), s = the sum of rows 0 and 2 of the inverse system matrix,
  // here with the corner weight and the 1/2 of the mean folded in
  const cornerWeight = doubleArea / 6;
  const scale = (0.5 * cornerWeight) / det;
  const s0 = m4 * m8 * scale;
  const s1 = -m1 * (m0 + m8) * scale;
  const s2 = m0 * m4 * scale;
  // with r0 = sum u du, r1 = sum (v du + u dv), r2 = sum v dv: (e + g) = sum_k dn_k . W_k
  const a0 = s0 * u0 + s1 * v0,
    b0 = s1 * u0 + s2 * v0;
  const a1 = s0 * u1 + s1 * v1,
    b1 = s1 * u1 + s2 * v1;
  const a2 = s0 * u2 + s1 * v2,
    b2 = s1 * u2 + s2 * v2;
  const w0x = a0 * tx + b0 * bx,
    w0y = a0 * ty + b0 * by,
    w0z = a0 * tz + b0 * bz;
  const w1x = a1 * tx + b1 * bx,
    w1y = a1 * ty + b1 * by,
    w1z = a1 * tz + b1 * bz;
  const w2x = a2 * tx + b2 * bx,
    w2y = a2 * ty + b2 * by,
    w2z = a2 * tz + b2 * bz;
  // dn_0 = n2 - n1, dn_1 = n0 - n2, dn_2 = n1 - n0, regrouped per corner
  out[offset] = w1x - w2x;
  out[offset + 1] = w1y - w2y;
  out[offset + 2] = w1z - w2z;
  out[offset + 3] = w2x - w0x;
  out[offset + 4] = w2y - w0y;
  out[offset + 5] = w2z - w0z;
  out[offset + 6] = w0x - w1x;
  out[offset + 7] = w0y - w1y;
  out[offset + 8] = w0z - w1z;
  return cornerWeight;
}

/**
 * A normal field, or a linear combination of fields (sum of weight x normals): the curvature
 * is linear in the field, so a combination costs no array of its own (issue 24: K(n_s) of
 * the band form, m - n + n_d, on a 1M-vertex mesh).
 */
export type NormalField = Float32Array | readonly { normals: Float32Array; weight: number }[];

/**
 * The mean curvature per vertex of several normal fields on one mesh (the shading normals n
 * and the smoothed normals n_s, say), in one pass over the faces: each face's frame, area
 * and least-squares system are computed once and serve every field.
 *
 * No vertex frame is needed at all. The mean curvature is half the trace of the tensor,
 * and the trace does not change when a face's tensor is rotated into a vertex's tangent
 * frame (a rigid rotation), so the vertex's mean curvature is the area-weighted mean of
 * its faces' (e + g) / 2, whatever frame computeVertexCurvature would have used (its own
 * field's, or the first field's: the same). Every field is therefore treated exactly alike.
 * The results differ from computeVertexCurvature(mesh, field).meanCurvature by rounding
 * only: that one's frames are built from float32 normals, unit to about 1e-7, which moves
 * its H by about 1e-7 of the model's largest |H| (equal when the normals are unit in double).
 *
 * Per face, (e + g) is linear in the three vertex normals, with coefficients from the
 * face's geometry alone (faceMeanCurvatureGradients): that is all a field costs per face.
 * `accumulate: 'float32'` sums the (about six) face terms of a vertex in float32, to about
 * 1e-6 of its H: the Worker's choice on a big mesh, where it halves the pass's memory.
 */
export function computeMeanCurvatures(
  mesh: IndexedMesh,
  normalFields: readonly NormalField[],
  accumulate: 'float64' | 'float32' = 'float64',
): Float32Array[] {
  const terms = normalFields.map((field) => (Array.isArray(field) ? field : [{ normals: field as Float32Array, weight: 1 }]));
  for (const field of terms) for (const { normals } of field) checkNormalField(mesh, normals, 'computeMeanCurvatures');
  const { positions, indices } = mesh;
  const vertexCount = positions.length / 3;
  const fieldCount = normalFields.length;
  // float32 sums (each ends as its own mean) and weights: a third of the memory, for a big mesh
  const Sum = accumulate === 'float32' ? Float32Array : Float64Array;
  const sums = normalFields.map(() => new Sum(vertexCount));
  const weight = new Sum(vertexCount);
  const g = new Float64Array(9);
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const cornerWeight = faceMeanCurvatureGradients(positions, indices, t, g, 0);
    if (cornerWeight === 0) continue;
    const i0 = indices[t],
      i1 = indices[t + 1],
      i2 = indices[t + 2];
    const a = 3 * i0,
      b = 3 * i1,
      c = 3 * i2;
    weight[i0] += cornerWeight;
    weight[i1] += cornerWeight;
    weight[i2] += cornerWeight;
    for (let field = 0; field < fieldCount; field++) {
      let h = 0;
      const fieldTerms = terms[field];
      for (let term = 0; term < fieldTerms.length; term++) {
        const { normals: n, weight } = fieldTerms[term];
        h +=
          weight *
          (n[a] * g[0] +
            n[a + 1] * g[1] +
            n[a + 2] * g[2] +
            (n[b] * g[3] + n[b + 1] * g[4] + n[b + 2] * g[5]) +
            (n[c] * g[6] + n[c + 1] * g[7] + n[c + 2] * g[8]));
      }
      const sum = sums[field];
      sum[i0] += h;
      sum[i1] += h;
      sum[i2] += h;
    }
  }
  if (accumulate === 'float32') {
    for (const sum of sums) for (let i = 0; i < vertexCount; i++) sum[i] = weight[i] > 0 ? sum[i] / weight[i] : 0;
    releaseBuffers(weight);
    return sums as Float32Array[];
  }
  // each sum is freed as its mean is made: one float32 field at a time beside them
  const means = sums.map((sum) => {
    const mean = new Float32Array(vertexCount);
    for (let i = 0; i < vertexCount; i++) if (weight[i] > 0) mean[i] = sum[i] / weight[i];
    releaseBuffers(sum);
    return mean;
  });
  releaseBuffers(weight);
  return means;
}

/**
 * The face geometry of computeMeanCurvatures kept for later fields of the same mesh (a
 * new n_s for every sigma): 9 doubles per face (72 bytes; 7 MB for 100k triangles). It
 * keeps no index array: the mesh's may be given away and come back as another one.
 */
export interface MeanCurvatureOperator {
  readonly faceCount: number;
  readonly vertexCount: number;
  /** G_0, G_1, G_2 per face (see faceMeanCurvatureGradients); zero for skipped faces. */
  readonly cornerGradients: Float64Array;
  /** 1 / (sum of the corner weights) per vertex; 0 where no face counts (H = 0 there). */
  readonly inverseWeight: Float64Array;
}

export function meanCurvatureOperator(mesh: IndexedMesh): MeanCurvatureOperator {
  const { positions, indices } = mesh;
  const vertexCount = positions.length / 3;
  const faceCount = Math.floor(indices.length / 3);
  const cornerGradients = new Float64Array(faceCount * 9);
  const weight = new Float64Array(vertexCount);
  for (let face = 0; face < faceCount; face++) {
    const t = 3 * face;
    const cornerWeight = faceMeanCurvatureGradients(positions, indices, t, cornerGradients, 9 * face);
    weight[indices[t]] += cornerWeight;
    weight[indices[t + 1]] += cornerWeight;
    weight[indices[t + 2]] += cornerWeight;
  }
  for (let i = 0; i < vertexCount; i++) weight[i] = weight[i] > 0 ? 1 / weight[i] : 0;
  return { faceCount, vertexCount, cornerGradients, inverseWeight: weight };
}

/** The mean curvature per vertex of one normal field on `mesh`, from the operator kept for it. */
export function applyMeanCurvatureOperator(operator: MeanCurvatureOperator, mesh: IndexedMesh, normals: Float32Array): Float32Array {
  const { faceCount, vertexCount, cornerGradients: g, inverseWeight } = operator;
  const { indices } = mesh;
  if (Math.floor(indices.length / 3) !== faceCount || mesh.positions.length !== 3 * vertexCount) {
    throw new RangeError(
      `applyMeanCurvatureOperator: the operator was made for ${faceCount} faces and ${vertexCount} vertices, the mesh has ${Math.floor(indices.length / 3)} and ${mesh.positions.length / 3}`,
    );
  }
  if (normals.length !== 3 * vertexCount) {
    throw new RangeError(
      `applyMeanCurvatureOperator: the normal field has ${normals.length} values, the mesh has ${3 * vertexCount} position values (one xyz normal per vertex is needed)`,
    );
  }
  const sum = new Float64Array(vertexCount);
  const n = normals;
  for (let t = 0, o = 0; t + 2 < indices.length; t += 3, o += 9) {
    const i0 = indices[t],
      i1 = indices[t + 1],
      i2 = indices[t + 2];
    const a = 3 * i0,
      b = 3 * i1,
      c = 3 * i2;
    const h =
      n[a] * g[o] +
      n[a + 1] * g[o + 1] +
      n[a + 2] * g[o + 2] +
      (n[b] * g[o + 3] + n[b + 1] * g[o + 4] + n[b + 2] * g[o + 5]) +
      (n[c] * g[o + 6] + n[c + 1] * g[o + 7] + n[c + 2] * g[o + 8]);
    sum[i0] += h;
    sum[i1] += h;
    sum[i2] += h;
  }
  const mean = new Float32Array(vertexCount);
  for (let i = 0; i < vertexCount; i++) mean[i] = sum[i] * inverseWeight[i];
  return mean;
}
