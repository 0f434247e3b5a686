// Helpers that stay finite for every input.

vec3 safeNormalize(vec3 v, vec3 fallback) {
  float lengthSquared = dot(v, v);
  return lengthSquared > 1e-30 ? v * inversesqrt(lengthSquared) : fallback;
}

// x^e for x >= 0, with 0^0 = 1 (GLSL leaves pow(0, e <= 0) undefined).
float safePow(float x, float e) {
  if (x <= 0.0) return e == 0.0 ? 1.0 : 0.0;
  return pow(x, e);
}
