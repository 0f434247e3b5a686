/**
 * The sharpened vertex normals n'_v whose vertex curvature K(n'_v) the vertex-exact
 * estimator reads (the reference the vertex estimator's (1 + lambda) K(n) - lambda K(n_s)
 * approximates).
 */

/** normalize(n + lambda (n - n_s)) per vertex; where the sum vanishes n is kept, as the shader does. */
export function sharpenedVertexNormals(shadingNormals: Float32Array, smoothedNormals: Float32Array, lambda: number): Float32Array {
  const sharpened = new Float32Array(shadingNormals.length);
  for (let i = 0; i < shadingNormals.length; i += 3) {
    let x = shadingNormals[i] + lambda * (shadingNormals[i] - smoothedNormals[i]);
    let y = shadingNormals[i + 1] + lambda * (shadingNormals[i + 1] - smoothedNormals[i + 1]);
    let z = shadingNormals[i + 2] + lambda * (shadingNormals[i + 2] - smoothedNormals[i + 2]);
    const length = Math.hypot(x, y, z);
    if (length > 1e-5 * (1 + Math.abs(lambda))) {
      x /= length;
      y /= length;
      z /= length;
    } else {
      [x, y, z] = [shadingNormals[i], shadingNormals[i + 1], shadingNormals[i + 2]];
    }
    sharpened[i] = x;
    sharpened[i + 1] = y;
    sharpened[i + 2] = z;
  }
  return sharpened;
}
