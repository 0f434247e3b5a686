/**
 * What the vertex estimator's K(n') reads per vertex (issue 24): the pair K(n_b), K(n_s),
 * interleaved, where n_b is n_d = normalize(G_sigma0 * n) of the detail floor, or n without
 * one. The shader forms K(n') = (1 + lambda) K(n_b) - lambda K(n_s), the curvature of
 * n_b + lambda (n_b - n_s): the floor keeps the detail finer than sigma_0 out of the curvature
 * as it keeps it out of the mask. With a floor the app holds the band form
 * m = normalize(n - n_d + n_s) (smoothedNormals.ts); the tensor fit is linear in the normal
 * field, so K(n_s) is K of m - n + n_d, up to m's normalisation.
 */

/**
 * n_s recovered from the band form m: m - n + n_d per component (not normalised: K is
 * linear), as a combination the curvature reads term by term, with no array of its own.
 */
export function smoothedNormalsOfBand(
  bandSmoothed: Float32Array,
  shadingNormals: Float32Array,
  detailNormals: Float32Array,
): { normals: Float32Array; weight: number }[] {
  if (bandSmoothed.length !== shadingNormals.length || detailNormals.length !== shadingNormals.length)
    throw new RangeError('smoothedNormalsOfBand: the normals belong to different meshes');
  return [
    { normals: bandSmoothed, weight: 1 },
    { normals: shadingNormals, weight: -1 },
    { normals: detailNormals, weight: 1 },
  ];
}

/** A combination's field as one array (sum of weight x normals). */
export function combinedField(terms: readonly { normals: Float32Array; weight: number }[]): Float32Array {
  const field = new Float32Array(terms[0].normals.length);
  for (const { normals, weight } of terms) for (let i = 0; i < field.length; i++) field[i] += weight * normals[i];
  return field;
}

/** Per vertex K(n_b), K(n_s), interleaved. */
export function curvaturePairs(ofBase: Float32Array, ofSmoothed: Float32Array): Float32Array {
  if (ofBase.length !== ofSmoothed.length) throw new RangeError('curvaturePairs: the curvatures belong to different meshes');
  const pairs = new Float32Array(2 * ofBase.length);
  for (let i = 0; i < ofBase.length; i++) {
    pairs[2 * i] = ofBase[i];
    pairs[2 * i + 1] = ofSmoothed[i];
  }
  return pairs;
}
