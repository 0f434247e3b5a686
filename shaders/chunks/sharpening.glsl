// Unsharp masking of the normal field (paper Eq. 6): n' = normalize(n + lambda (n - n_s)).
// n - n_s is the high-frequency part; lambda < 0 smooths. Where the sum vanishes
// (n_s opposite n, lambda = -1/2) the unsharpened normal is kept.

uniform float lambdaSharp;

vec3 sharpenNormal(vec3 normal, vec3 smoothedNormal, float lambda) {
  if (lambda == 0.0) return normal; // exactly the plain style, bit for bit
  vec3 highFrequency = normal - smoothedNormal;
  return safeNormalize(normal + lambda * highFrequency, normal);
}
