// Signed mean curvature in screen space, dimensionless (mean curvature x model radius),
// convex > 0.
//
// Shape operator: over a pixel step the surface moves by dp and its normal by dn = S dp.
// With G_ij = dp_i . dp_j and B_ij = dp_i . dn_j, H = trace(G^-1 B) / 2. The positions
// arrive in units of the model radius, so H needs no further scaling and does not change
// with zoom, resolution or model size.

float shapeOperatorCurvature(vec3 position, vec3 normal) {
  vec3 dpdx = dFdx(position);
  vec3 dpdy = dFdy(position);
  vec3 dndx = dFdx(normal);
  vec3 dndy = dFdy(normal);
  float g11 = dot(dpdx, dpdx);
  float g12 = dot(dpdx, dpdy);
  float g22 = dot(dpdy, dpdy);
  float det = g11 * g22 - g12 * g12;
  // A footprint collapsed to a line (edge-on) has no second fundamental form to measure.
  if (!(det > 1e-6 * g11 * g22) || !(det > 0.0)) return 0.0;
  float traceGinvB = (g22 * dot(dpdx, dndx) - g12 * (dot(dpdx, dndy) + dot(dpdy, dndx)) + g11 * dot(dpdy, dndy)) / det;
  return clamp(0.5 * traceGinvB, -1e4, 1e4);
}

#ifdef CURVATURE_METHOD_SEED
// The seed's heuristic (madebyevan.com/shaders/curvature), kept for comparison. Its
// value depends on screen resolution, field of view and distance, hence the clamp.
float seedCurvature(vec3 normal, float linearDepth) {
  vec3 dx = dFdx(normal);
  vec3 dy = dFdy(normal);
  float value = (cross(normal - dx, normal + dx).y - cross(normal - dy, normal + dy).x) * 4.0 / max(linearDepth, 1e-30);
  return clamp(value, -1.0, 1.0);
}
#endif

float meanCurvature(vec3 positionOverRadius, vec3 normal, float radius) {
#ifdef CURVATURE_METHOD_SEED
  return seedCurvature(normal, -positionOverRadius.z * radius);
#else
  return shapeOperatorCurvature(positionOverRadius, normal);
#endif
}
