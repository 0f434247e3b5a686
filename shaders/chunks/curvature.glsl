// Signed mean curvature in screen space, dimensionless (mean curvature x model radius),
// convex > 0. One estimator per variant:
//   (default)                 shape operator from dFdx/dFdy, single pass
//   CURVATURE_METHOD_HESSIAN  the paper's image-space method, from a depth-gradient pass
//   CURVATURE_METHOD_VERTEX   per-vertex tensors computed in the Worker, interpolated
//                             (VERTEX_CURVATURE_EXACT: of the sharpened vertex normals)
//   CURVATURE_METHOD_SEED     the seed's heuristic
//   CURVATURE_METHOD_ANALYTIC the test surface's closed form (report only, chunks/analyticCurvature.glsl)
// Each returns a CurvatureEstimate: valid is false where the estimator has nothing to
// measure (edge-on footprints, pixels across silhouettes), and the value is then 0.

struct CurvatureEstimate {
  float value;
  bool valid;
};

#if defined(CURVATURE_METHOD_SEED)
#include "chunks/curvatureSeed.glsl"

#elif defined(CURVATURE_METHOD_HESSIAN)
#include "chunks/curvatureHessian.glsl"

#elif defined(CURVATURE_METHOD_VERTEX)
// Per-vertex tensors, interpolated: no 2x2-quad or per-triangle steps. The tensor fit is
// linear in the normal field, so unsharp masking of n carries over to its curvature:
// K(n + lambda (n - n_s)) = (1 + lambda) K(n) - lambda K(n_s), up to the normalisation.
// With a detail floor, n_d stands for n (K(n_d + lambda (n_d - n_s))): detail finer than
// sigma_0 is left out of the curvature as it is out of the mask (issue 24). That combination
// is linear too, so unless the probe needs K(n) apart, the vertex stage forms it per vertex
// (lambda = lambdaSharp) and one varying carries K(n') itself.
#if defined(USE_SHARPENING) && !defined(MEASURE_PROBE)
in float vSharpenedCurvature; // K(n'), sharpened with lambdaSharp (shading.vert.glsl)
#else
in float vVertexCurvature; // K(n)
#ifdef USE_SHARPENING
in vec2 vSharpeningCurvature; // K(n_b), K(n_s); with VERTEX_CURVATURE_EXACT, K(n), K(n'_v)
#endif
#endif

// sharpening is lambdaSharp for n', 0 for n (the probe only)
float vertexCurvatureOf(float sharpening) {
#if defined(USE_SHARPENING) && !defined(MEASURE_PROBE)
  return vSharpenedCurvature;
#elif defined(USE_SHARPENING) && defined(VERTEX_CURVATURE_EXACT)
  return sharpening == 0.0 ? vVertexCurvature : vSharpeningCurvature.y;
#elif defined(USE_SHARPENING)
  return sharpening == 0.0 ? vVertexCurvature : (1.0 + sharpening) * vSharpeningCurvature.x - sharpening * vSharpeningCurvature.y;
#else
  return vVertexCurvature;
#endif
}

#elif defined(CURVATURE_METHOD_ANALYTIC)
#include "chunks/analyticCurvature.glsl"

#else
// Over a pixel step the surface moves by dp and its normal by dn = S dp. With
// G_ij = dp_i . dp_j and B_ij = dp_i . dn_j, H = trace(G^-1 B) / 2. The positions arrive
// in units of the model radius, so H needs no further scaling and does not change with
// zoom, resolution or model size.
CurvatureEstimate shapeOperatorCurvature(vec3 position, vec3 normal) {
  vec3 dpdx = dFdx(position);
  vec3 dpdy = dFdy(position);
  vec3 dndx = dFdx(normal);
  vec3 dndy = dFdy(normal);
  float g11 = dot(dpdx, dpdx);
  float g12 = dot(dpdx, dpdy);
  float g22 = dot(dpdy, dpdy);
  float det = g11 * g22 - g12 * g12;
  // A footprint collapsed to a line (edge-on) has no second fundamental form to measure.
  if (!(det > 1e-6 * g11 * g22) || !(det > 0.0)) return CurvatureEstimate(0.0, false);
  float traceGinvB = (g22 * dot(dpdx, dndx) - g12 * (dot(dpdx, dndy) + dot(dpdy, dndx)) + g11 * dot(dpdy, dndy)) / det;
  return CurvatureEstimate(clamp(0.5 * traceGinvB, -1e4, 1e4), true);
}
#endif

// sharpening: the lambda that made `normal` from n (0 for n itself); only the vertex
// estimators need it, the screen-space ones differentiate `normal` directly.
// The seed, vertex and analytic estimators measure every pixel.
CurvatureEstimate meanCurvature(vec3 positionOverRadius, vec3 normal, float radius, float sharpening) {
#if defined(CURVATURE_METHOD_SEED)
  return CurvatureEstimate(seedCurvature(normal, -positionOverRadius.z * radius), true);
#elif defined(CURVATURE_METHOD_HESSIAN)
  return hessianCurvature();
#elif defined(CURVATURE_METHOD_VERTEX)
  return CurvatureEstimate(vertexCurvatureOf(sharpening), true);
#elif defined(CURVATURE_METHOD_ANALYTIC)
  return CurvatureEstimate(analyticMeanCurvature(vObjectPosition) * objectRadius, true);
#else
  return shapeOperatorCurvature(positionOverRadius, normal);
#endif
}
