// Signed mean curvature in screen space, dimensionless (mean curvature x model radius),
// convex > 0. One estimator per variant:
//   (default)                 shape operator from dFdx/dFdy, single pass
//   CURVATURE_METHOD_HESSIAN  the paper's image-space method, from a depth-gradient pass
//   CURVATURE_METHOD_VERTEX   the per-vertex tensor computed on the CPU, interpolated
//   CURVATURE_METHOD_SEED     the seed's heuristic
// curvatureValid is set to 0 where the estimator has nothing to measure (edge-on
// footprints, pixels across silhouettes); the curvature is then 0.

float curvatureValid;

#if defined(CURVATURE_METHOD_SEED)
// madebyevan.com/shaders/curvature, as the seed used it. Its value depends on screen
// resolution, field of view, distance and model units, hence the clamp.
float seedCurvature(vec3 normal, float linearDepth) {
  vec3 dx = dFdx(normal);
  vec3 dy = dFdy(normal);
  float value = (cross(normal - dx, normal + dx).y - cross(normal - dy, normal + dy).x) * 4.0 / max(linearDepth, 1e-30);
  return clamp(value, -1.0, 1.0);
}

#elif defined(CURVATURE_METHOD_HESSIAN)
// Pass 1 (PASS_DEPTH_GRADIENT) stored per pixel g = -n.xy / n.z^f, the view depth / L and
// coverage. Here the Hessian of the depth field is differentiated with 3x3 Sobel filters:
// H ~ -(d gx/dx + d gy/dy) / 2, per pixel, divided by the pixel's footprint in model
// radii. f = 1 is the depth Hessian itself; f = 0 differentiates n.xy, the exact mean
// curvature under orthographic projection. Pixels whose 3x3 neighbourhood leaves the
// model or jumps in depth (a second difference larger than a footprint) are rejected.
uniform sampler2D depthGradientMap;
uniform float pixelFootprintPerDepth; // 2 tan(fov / 2) / viewport height in pixels

float hessianCurvature() {
  ivec2 centre = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(depthGradientMap, 0) - 1;
  vec4 s[9];
  for (int k = 0; k < 9; k++) {
    ivec2 offset = ivec2(k % 3 - 1, k / 3 - 1);
    s[k] = texelFetch(depthGradientMap, clamp(centre + offset, ivec2(0), last), 0);
    if (s[k].w < 0.5) return 0.0;
  }
  float footprint = s[4].z * pixelFootprintPerDepth;
  float jump = max(max(abs(s[3].z + s[5].z - 2.0 * s[4].z), abs(s[1].z + s[7].z - 2.0 * s[4].z)),
                   max(abs(s[0].z + s[8].z - 2.0 * s[4].z), abs(s[2].z + s[6].z - 2.0 * s[4].z)));
  if (!(jump <= footprint) || !(footprint > 0.0)) return 0.0;
  float dgxdx = ((s[2].x + 2.0 * s[5].x + s[8].x) - (s[0].x + 2.0 * s[3].x + s[6].x)) / 8.0;
  float dgydy = ((s[6].y + 2.0 * s[7].y + s[8].y) - (s[0].y + 2.0 * s[1].y + s[2].y)) / 8.0;
  curvatureValid = 1.0;
  return clamp(-(dgxdx + dgydy) / (2.0 * footprint), -1e4, 1e4);
}

#elif defined(CURVATURE_METHOD_VERTEX)
in float vVertexCurvature;

#else
// Over a pixel step the surface moves by dp and its normal by dn = S dp. With
// G_ij = dp_i . dp_j and B_ij = dp_i . dn_j, H = trace(G^-1 B) / 2. The positions arrive
// in units of the model radius, so H needs no further scaling and does not change with
// zoom, resolution or model size.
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
  curvatureValid = 1.0;
  return clamp(0.5 * traceGinvB, -1e4, 1e4);
}
#endif

float meanCurvature(vec3 positionOverRadius, vec3 normal, float radius) {
  curvatureValid = 0.0;
#if defined(CURVATURE_METHOD_SEED)
  curvatureValid = 1.0;
  return seedCurvature(normal, -positionOverRadius.z * radius);
#elif defined(CURVATURE_METHOD_HESSIAN)
  return hessianCurvature();
#elif defined(CURVATURE_METHOD_VERTEX)
  curvatureValid = 1.0;
  return vVertexCurvature;
#else
  return shapeOperatorCurvature(positionOverRadius, normal);
#endif
}
