// Geometry-based shading: vertex stage. three.js supplies position, normal and the
// matrices. Positions are passed in units of the model radius so that the curvature,
// built from their derivatives, is dimensionless and well-scaled for any model size.

uniform float modelRadius; // characteristic length L, in view-space units

out vec3 vViewPosition; // view space / L
#if !defined(USE_SHARPENING) || defined(USE_ALL_NORMALS)
out vec3 vNormal; // view space
#endif

#if defined(MEASURE_POSITION) || defined(CURVATURE_METHOD_ANALYTIC)
out vec3 vObjectPosition;
#endif

#ifdef CURVATURE_METHOD_VERTEX
#if !defined(USE_SHARPENING) || defined(MEASURE_PROBE)
in float vertexCurvature; // K(n): mean curvature x model radius, from the Worker's tensor
#endif
#if defined(USE_SHARPENING) && !defined(MEASURE_PROBE)
// K(n') is combined here, once per vertex, into one varying (see chunks/curvature.glsl)
#define SHARPENED_CURVATURE_PER_VERTEX
out float vSharpenedCurvature;
#else
out float vVertexCurvature;
#endif
#ifdef USE_SHARPENING
// The pair K(n_b), K(n_s) (n_b: n_d of the detail floor, or n), or K(n), K(n'_v) for
// vertex-exact; the left side of a comparison has its own.
#ifdef SHARPENING_CURVATURE_LEFT
in vec2 sharpeningCurvatureLeft;
#define SHARPENING_CURVATURE sharpeningCurvatureLeft
#else
in vec2 sharpeningCurvature;
#define SHARPENING_CURVATURE sharpeningCurvature
#endif
#ifndef SHARPENED_CURVATURE_PER_VERTEX
out vec2 vSharpeningCurvature;
#endif
#endif
#endif

#ifdef USE_SHARPENING
#include "chunks/common.glsl"
#include "chunks/sharpening.glsl"
// The left side of a comparison with a sigma of its own reads a second buffer.
#ifdef SMOOTH_NORMAL_LEFT
in vec3 smoothNormalLeft;
#define SMOOTHED_NORMAL smoothNormalLeft
#else
in vec3 smoothNormal;
#define SMOOTHED_NORMAL smoothNormal
#endif
out vec3 vSharpenedNormal; // n', view space, unit (or n itself, untouched, for lambda = 0)
#if defined(USE_ALL_NORMALS)
out vec3 vSmoothNormal; // view space
#endif
#endif

#ifdef STYLE_EXAGGERATED_SHADING
#include "chunks/exaggeratedShadingVertex.glsl"
#endif

void main() {
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  vViewPosition = viewPosition.xyz / modelRadius;
  vec3 viewNormal = normalMatrix * normal;
#if !defined(USE_SHARPENING) || defined(USE_ALL_NORMALS)
  vNormal = viewNormal;
#endif
#ifdef USE_SHARPENING
  vec3 viewSmoothedNormal = normalMatrix * SMOOTHED_NORMAL;
  vSharpenedNormal = vertexSharpenedNormal(viewNormal, viewSmoothedNormal, lambdaSharp);
#if defined(USE_ALL_NORMALS)
  vSmoothNormal = viewSmoothedNormal;
#endif
#endif
#if defined(MEASURE_POSITION) || defined(CURVATURE_METHOD_ANALYTIC)
  vObjectPosition = position;
#endif
#if defined(SHARPENED_CURVATURE_PER_VERTEX) && defined(VERTEX_CURVATURE_EXACT)
  vSharpenedCurvature = lambdaSharp == 0.0 ? SHARPENING_CURVATURE.x : SHARPENING_CURVATURE.y;
#elif defined(SHARPENED_CURVATURE_PER_VERTEX)
  vSharpenedCurvature = (1.0 + lambdaSharp) * SHARPENING_CURVATURE.x - lambdaSharp * SHARPENING_CURVATURE.y;
#elif defined(CURVATURE_METHOD_VERTEX)
  vVertexCurvature = vertexCurvature;
#ifdef USE_SHARPENING
  vSharpeningCurvature = SHARPENING_CURVATURE;
#endif
#endif
#ifdef STYLE_EXAGGERATED_SHADING
  passScaleNormals();
#endif
  gl_Position = projectionMatrix * viewPosition;
}
