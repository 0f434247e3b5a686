/**
 * What the vertex estimator's K(n') reads per vertex (issue 24): the pair K(n_b), K(n_s),
 * interleaved, where n_b is n_d = normalize(G_sigma0 * n) of the detail floor, or n without
 * one. The shader forms K(n') = (1 + lambda) K(n_b) - lambda K(n_s), the curvature of
 * n_b + lambda (n_b - n_s): the floor keeps the detail finer than sigma_0 out of the curvature
 * as it keeps it out of the mask. The smoothed normal the app holds with a floor is the band
 * form m = normalize(n - n_d + n_s) (smoothedNormals.ts); the tensor fit is linear in the
 * normal field, so K(n_s) = K(m) - K(n) + K(n_d), up to m's normalisation.
 */

/**
 * @param ofShading K(n) per vertex.
 * @param ofField K of the side's smoothed normals m (or of the sharpened vertex normals, vertex-exact, with no floor).
 * @param ofDetail K(n_d) of the floor, null without one.
 */
export function sharpeningCurvaturePairs(ofShading: Float32Array, ofField: Float32Array, ofDetail: Float32Array | null): Float32Array {
  if (ofShading.length !== ofField.length || (ofDetail && ofDetail.length !== ofField.length))
    throw new RangeError('sharpeningCurvaturePairs: the curvatures belong to different meshes');
  const pairs = new Float32Array(2 * ofField.length);
  for (let i = 0; i < ofField.length; i++) {
    const base = ofDetail ? ofDetail[i] : ofShading[i];
    pairs[2 * i] = base;
    pairs[2 * i + 1] = ofDetail ? ofField[i] - ofShading[i] + base : ofField[i];
  }
  return pairs;
}
