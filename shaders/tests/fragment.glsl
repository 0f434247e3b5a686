// The body of shaders/shading.frag.glsl main() with its varyings, the light and the
// curvature given per sample instead of interpolated / derived, so that every style can be
// evaluated on chosen inputs. Includes and #ifdefs mirror the real fragment shader; the
// style and features come from the harness's defines (STYLE_*, USE_SHARPENING,
// USE_REFLECTANCE_SCALING), the parameters from the same uniforms the app sets.
// in0.xyz = vNormal, in0.w = facing (+1 front, -1 back)
// in1.xyz = vSmoothNormal, in1.w = curvature (dimensionless)
// in2.xyz = vViewPosition (over the model radius)
// in3.xyz = lightDirection (view space, towards the light)
// out.rgb = the unclamped colour (MEASURE_COLOR), out.w = P (0 without scaling)

#include "chunks/common.glsl"

#ifdef USE_SHARPENING
#include "chunks/sharpening.glsl"
#endif

#ifdef USE_REFLECTANCE_SCALING
#include "chunks/reflectanceScaling.glsl"
#define SCALED(delta) reflectanceScaling(delta, curvatureP)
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

vec4 kernel(vec4 in0, vec4 in1, vec4 in2, vec4 in3) {
  vec3 vNormal = in0.xyz;
  float facing = in0.w;
  vec3 vSmoothNormal = in1.xyz;
  float curvature = in1.w;
  vec3 vViewPosition = in2.xyz;
  vec3 lightDirection = in3.xyz;

  vec3 normal = facing * safeNormalize(vNormal, vec3(0.0, 0.0, 1.0));
#ifdef USE_SHARPENING
  vec3 smoothedNormal = facing * safeNormalize(vSmoothNormal, normal);
  vec3 shadedNormal = sharpenNormal(normal, smoothedNormal, lambdaSharp);
#else
  vec3 shadedNormal = normal;
#endif
  float P = 0.0;
#ifdef USE_REFLECTANCE_SCALING
  curvatureP = curvatureMapping(curvature);
  P = curvatureP;
#endif
  vec3 viewDirection = safeNormalize(-vViewPosition, vec3(0.0, 0.0, 1.0));
  vec3 color = vec3(0.0);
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
  return vec4(color, P);
}
