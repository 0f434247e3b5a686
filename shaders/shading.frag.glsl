// Geometry-based shading: fragment stage. One source, many variants: the #defines set
// by src/render/shaderVariant.ts choose the style and include only what it needs.
//   STYLE_LAMBERT | STYLE_BLINN_PHONG | STYLE_TOON | STYLE_GOOCH | STYLE_NORMAL_VIEW | STYLE_CURVATURE_VIEW
//   USE_SHARPENING            smoothed-normal varying and unsharp masking (Eq. 6)
//   SMOOTH_NORMAL_LEFT        (vertex stage) the smoothed normal comes from smoothNormalLeft
//   USE_CURVATURE             screen-space mean curvature
//   CURVATURE_METHOD_*        HESSIAN, VERTEX or SEED instead of the shape operator; ANALYTIC
//                             (report only) with one ANALYTIC_<surface>: the closed form
//   PASS_DEPTH_GRADIENT       pass 1 of the Hessian method: (g.xy, depth / L, 1)
//   USE_REFLECTANCE_SCALING   G(delta, P) on each term (Eq. 8)
//   MEASURE_COLOR             unclamped colour, alpha 1, for float read-back (tests, reports)
//   MEASURE_CURVATURE         (curvature, valid, 0, 1) for float read-back
//   MEASURE_POSITION          (object-space position, 1): which surface point a pixel shows
//   MEASURE_PROBE             the pixel probe's values (chunks/pixelProbe.glsl)

layout(location = 0) out highp vec4 fragColor;

in vec3 vViewPosition;
in vec3 vNormal;
#ifdef USE_SHARPENING
in vec3 vSmoothNormal;
#endif
#if defined(MEASURE_POSITION) || defined(CURVATURE_METHOD_ANALYTIC)
in vec3 vObjectPosition;
#endif

uniform float modelRadius;
uniform vec3 lightDirection; // view space, unit, towards the light
#ifdef PASS_DEPTH_GRADIENT
uniform float hessianForeshortening; // f in g = -n.xy / n.z^f
#endif

#include "chunks/common.glsl"

#ifdef USE_SHARPENING
#include "chunks/sharpening.glsl"
#endif

#ifdef USE_CURVATURE
#include "chunks/curvature.glsl"
#endif

#ifdef USE_REFLECTANCE_SCALING
#include "chunks/reflectanceScaling.glsl"
#define SCALED(delta) reflectanceScalingFromExp(delta, curvatureExpP)
#else
#define SCALED(delta) (delta)
#endif

#if defined(STYLE_LAMBERT) || defined(STYLE_BLINN_PHONG)
#include "chunks/blinnPhong.glsl"
#elif defined(STYLE_TOON)
#include "chunks/toon.glsl"
#elif defined(STYLE_GOOCH)
#include "chunks/gooch.glsl"
#elif defined(STYLE_CURVATURE_VIEW)
#include "chunks/divergingColormap.glsl"
#endif

#ifdef MEASURE_PROBE
#include "chunks/pixelProbe.glsl"
#endif

void main() {
  // Back faces of open meshes are shaded as seen, so their normal faces the viewer.
  float facing = gl_FrontFacing ? 1.0 : -1.0;
  // facing applied before normalising, so a vanished normal falls back towards the viewer
  vec3 normal = safeNormalize(facing * vNormal, vec3(0.0, 0.0, 1.0));

#ifdef USE_SHARPENING
  vec3 smoothedNormal = safeNormalize(facing * vSmoothNormal, normal);
  vec3 shadedNormal = sharpenNormal(normal, smoothedNormal, lambdaSharp);
#else
  vec3 shadedNormal = normal;
#endif

#ifdef PASS_DEPTH_GRADIENT
  vec2 depthGradient = -shadedNormal.xy / pow(max(shadedNormal.z, 1e-3), hessianForeshortening);
  fragColor = vec4(depthGradient, -vViewPosition.z, 1.0);
  return;
#endif

#ifdef USE_CURVATURE
  // Derivatives are taken here, in uniform control flow, never inside a branch.
  float curvature = meanCurvature(vViewPosition, shadedNormal, modelRadius);
#ifdef MEASURE_PROBE
  float curvatureOfNormal = meanCurvature(vViewPosition, normal, modelRadius);
#endif
#endif

#ifdef USE_REFLECTANCE_SCALING
  curvatureP = curvatureMapping(curvature);
  curvatureExpP = expOfCurvatureMapping(curvatureP);
#endif

  vec3 viewDirection = safeNormalize(-vViewPosition, vec3(0.0, 0.0, 1.0));
  vec3 color;

#if defined(STYLE_LAMBERT)
  color = lambertShading(shadedNormal, lightDirection);
#elif defined(STYLE_BLINN_PHONG)
  color = blinnPhongShading(shadedNormal, lightDirection, viewDirection);
#elif defined(STYLE_TOON)
  color = toonShading(shadedNormal, lightDirection, viewDirection);
#elif defined(STYLE_GOOCH)
  color = goochShading(shadedNormal, lightDirection, viewDirection);
#elif defined(STYLE_NORMAL_VIEW)
  color = 0.5 * shadedNormal + 0.5;
#elif defined(STYLE_CURVATURE_VIEW)
  color = divergingColor(curvature / curvatureRange);
#endif

#if defined(MEASURE_PROBE)
  fragColor = probeValues(normal, smoothedNormal, shadedNormal, curvatureOfNormal, curvature, curvatureP);
#elif defined(MEASURE_CURVATURE) && defined(USE_CURVATURE)
  fragColor = vec4(curvature, curvatureValid, 0.0, 1.0);
#elif defined(MEASURE_POSITION)
  fragColor = vec4(vObjectPosition, 1.0);
#elif defined(MEASURE_COLOR)
  fragColor = vec4(color, 1.0);
#else
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
#endif
}
