// The seed's screen-space estimator (CURVATURE_METHOD_SEED), included by curvature.glsl.
// madebyevan.com/shaders/curvature, as the seed used it. Its value depends on screen
// resolution, field of view, distance and model units, hence the clamp.
float seedCurvature(vec3 normal, float linearDepth) {
  vec3 dx = dFdx(normal);
  vec3 dy = dFdy(normal);
  float value = (cross(normal - dx, normal + dx).y - cross(normal - dy, normal + dy).x) * 4.0 / max(linearDepth, 1e-30);
  return clamp(value, -1.0, 1.0);
}
