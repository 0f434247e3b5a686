// Geometry-based shading: fragment stage. One source, many variants: the #defines set
// by src/render/shaderVariant.ts choose the style and include only what it needs. The
// shading itself is chunks/shadeSurface.glsl, which the GPU test kernel runs too.
//   STYLE_<STYLE>             the style (src/modes/<style>/): its chunks and colour come in
//                             through chunks/shadeSurface.glsl (src/render/styleChunks.ts); the
//                             peer methods' read the buffer of shaders/depthGradient.frag.glsl
//   USE_ALL_NORMALS           n and n_s reach this stage besides n': the pixel probe's, and
//                             a style's that declares readsNormals (the unsharp mask n - n_s)
//   USE_SHARPENING            unsharp masking (Eq. 6), per vertex: the varying is n'
//   SMOOTH_NORMAL_LEFT        (vertex stage) the smoothed normal comes from smoothNormalLeft
//   USE_CURVATURE             screen-space mean curvature
//   CURVATURE_METHOD_*        HESSIAN, VERTEX or SEED instead of the shape operator; ANALYTIC
//                             (report only) with one ANALYTIC_<surface>: the closed form
//   VERTEX_CURVATURE_EXACT    (vertex) n' has its own per-vertex tensor, not the combination
//   SHARPENING_CURVATURE_LEFT (vertex stage) the left side's K(n_s) / K(n'_v) attribute
//   USE_REFLECTANCE_SCALING   G(delta, P) on each term (Eq. 8)
//   CURVATURE_MAPPING_SQUARE | CURVATURE_MAPPING_LINEAR  P without pow for alpha 2 or 1
//   MEASURE_COLOR             unclamped colour, alpha 1, for float read-back (tests, reports)
//   MEASURE_CURVATURE         (curvature, valid, 0, 1) for float read-back
//   MEASURE_POSITION          (object-space position, 1): which surface point a pixel shows
//   MEASURE_PROBE             the pixel probe's values (chunks/pixelProbe.glsl)

layout(location = 0) out highp vec4 fragColor;

in vec3 vViewPosition;
#if !defined(USE_SHARPENING) || defined(USE_ALL_NORMALS)
in vec3 vNormal;
#else
#define vNormal vec3(0.0)
#endif
#ifdef USE_SHARPENING
in vec3 vSharpenedNormal;
#else
#define vSharpenedNormal vec3(0.0)
#endif
#if defined(USE_SHARPENING) && defined(USE_ALL_NORMALS)
in vec3 vSmoothNormal;
#else
#define vSmoothNormal vec3(0.0)
#endif
#if defined(MEASURE_POSITION) || defined(CURVATURE_METHOD_ANALYTIC)
in vec3 vObjectPosition;
#endif

uniform float modelRadius;
uniform vec3 lightDirection; // view space, unit, towards the light

#include "chunks/shadeSurface.glsl"

#ifdef MEASURE_PROBE
#include "chunks/pixelProbe.glsl"
#endif

void main() {
  // Back faces of open meshes are shaded as seen, so their normal faces the viewer.
  float facing = gl_FrontFacing ? 1.0 : -1.0;

  SurfaceShading surface = shadeSurface(vNormal, vSmoothNormal, vSharpenedNormal, facing, vViewPosition, modelRadius, lightDirection, 0.0);

#if defined(MEASURE_PROBE)
  fragColor = probeValues(surface.normal, surface.smoothedNormal, surface.shadedNormal, surface.curvatureOfNormal, surface.curvature, surface.curvatureP, surface.peerCurvature, surface.peerFactor);
#elif defined(MEASURE_CURVATURE) && defined(USE_CURVATURE)
  fragColor = vec4(surface.curvature, surface.curvatureValid ? 1.0 : 0.0, 0.0, 1.0);
#elif defined(MEASURE_POSITION)
  fragColor = vec4(vObjectPosition, 1.0);
#elif defined(MEASURE_COLOR)
  fragColor = vec4(surface.color, 1.0);
#else
  fragColor = vec4(clamp(surface.color, 0.0, 1.0), 1.0);
#endif
}
