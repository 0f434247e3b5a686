// Helpers that stay finite for every input.

// v / |v|, or the fallback where v has no direction (zero, NaN or infinite components).
// The vector is first divided by its largest |component|, so |v|^2 can neither overflow
// (|v| > 1.8e19 made dot(v, v) = inf and the result 0) nor underflow (|v| < 1e-19 gave 0):
// any finite non-zero vector keeps its direction.
vec3 safeNormalize(vec3 v, vec3 fallback) {
  vec3 magnitude = abs(v);
  float largest = max(max(magnitude.x, magnitude.y), magnitude.z);
  // false for 0 and NaN; isinf: an infinite component has no finite direction to keep
  if (!(largest > 0.0) || isinf(largest)) return fallback;
  vec3 scaled = v / largest; // largest |component| is 1, so 1 <= |scaled|^2 <= 3
  float lengthSquared = dot(scaled, scaled);
  if (!(lengthSquared >= 1.0)) return fallback; // a NaN component
  return scaled * inversesqrt(lengthSquared);
}

// x^e for x >= 0, with 0^0 = 1 (GLSL leaves pow(0, e <= 0) undefined).
float safePow(float x, float e) {
  if (x <= 0.0) return e == 0.0 ? 1.0 : 0.0;
  return pow(x, e);
}
