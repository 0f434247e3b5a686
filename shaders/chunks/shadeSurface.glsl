// The shading of one fragment: n, n_s, n', curvature, P and the style's colour. Shared by
// the shipped fragment stage (shaders/shading.frag.glsl) and the GPU test kernel
// (shaders/tests/fragment.glsl), so the stability and harness tests run the code that ships.
// The caller passes the interpolated inputs. With CURVATURE_GIVEN (the kernel) the
// curvature is the caller's too; otherwise the selected estimator measures it here.

#include "chunks/common.glsl"

#ifdef USE_SHARPENING
#include "chunks/sharpening.glsl"
#endif

#if defined(USE_CURVATURE) && !defined(CURVATURE_GIVEN)
#include "chunks/curvature.glsl"
#endif

// SCALED(delta, expP) is G(delta, P) given exp(P); the styles take expP as an argument.
#ifdef USE_REFLECTANCE_SCALING
#include "chunks/reflectanceScaling.glsl"
#define SCALED(delta, expP) reflectanceScalingFromExp(delta, expP)
#else
#define SCALED(delta, expP) (delta)
#endif

#if defined(STYLE_LAMBERT) || defined(STYLE_BLINN_PHONG)
#include "chunks/blinnPhong.glsl"
#elif defined(STYLE_TOON)
#include "chunks/toon.glsl"
#elif defined(STYLE_GOOCH)
#include "chunks/gooch.glsl"
#elif defined(STYLE_CURVATURE_VIEW)
#include "chunks/divergingColormap.glsl"
#elif defined(STYLE_MASK_VIEW)
#include "chunks/unsharpMask.glsl"
#elif defined(STYLE_RADIANCE_SCALING)
#include "chunks/blinnPhong.glsl"
#include "chunks/radianceScalingVergne.glsl"
#elif defined(STYLE_SCREEN_SPACE_CAVITY)
#include "chunks/blinnPhong.glsl"
#include "chunks/screenSpaceCavity.glsl"
#elif defined(STYLE_EXAGGERATED_SHADING)
#include "chunks/blinnPhong.glsl"
#include "chunks/exaggeratedShading.glsl"
#elif defined(STYLE_MATCAP)
#include "chunks/matcap.glsl"
#endif

struct SurfaceShading {
  vec3 normal;             // n, turned towards the viewer
  vec3 smoothedNormal;     // n_s (n without sharpening)
  vec3 shadedNormal;       // n' (n without sharpening)
  float curvature;         // of n' (0 where the variant has no curvature)
  bool curvatureValid;     // whether the estimator measured it (false: curvature is 0)
  float curvatureOfNormal; // of n (MEASURE_PROBE only, else 0)
  float curvatureP;        // P (0 without reflectance scaling)
  float peerCurvature;     // a peer method's own screen-space curvature c (0 in the paper's modes); exaggerated shading's shade c
  float peerFactor;        // what it scales by: radiance scaling's warp, the cavity's c + 1 (else 1); exaggerated shading's n_0 . l_0
  vec3 color;              // unclamped
};

// n, n_s and n': all that the depth-gradient pass needs. n' arrives interpolated from the
// vertex stage (vertexSharpenedNormal); n and n_s are only formed for the pixel probe.
SurfaceShading surfaceNormals(vec3 interpolatedNormal, vec3 interpolatedSmoothNormal, vec3 interpolatedSharpenedNormal, float facing) {
  SurfaceShading surface;
  // facing applied before normalising, so a vanished normal falls back towards the viewer
#ifdef USE_SHARPENING
  surface.shadedNormal = safeNormalize(facing * interpolatedSharpenedNormal, vec3(0.0, 0.0, 1.0));
#if defined(MEASURE_PROBE) || defined(STYLE_MASK_VIEW)
  surface.normal = safeNormalize(facing * interpolatedNormal, vec3(0.0, 0.0, 1.0));
  surface.smoothedNormal = safeNormalize(facing * interpolatedSmoothNormal, surface.normal);
#else
  surface.normal = surface.shadedNormal;
  surface.smoothedNormal = surface.shadedNormal;
#endif
#else
  surface.normal = safeNormalize(facing * interpolatedNormal, vec3(0.0, 0.0, 1.0));
  surface.smoothedNormal = surface.normal;
  surface.shadedNormal = surface.normal;
#endif
  surface.curvature = 0.0;
  surface.curvatureValid = false;
  surface.curvatureOfNormal = 0.0;
  surface.curvatureP = 0.0;
  surface.peerCurvature = 0.0;
  surface.peerFactor = 1.0;
  surface.color = vec3(0.0);
  return surface;
}

// viewPosition is in model radii (radius: the model radius, for the seed heuristic's depth);
// lightDir is in view space, towards the light.
SurfaceShading shadeSurface(vec3 interpolatedNormal, vec3 interpolatedSmoothNormal, vec3 interpolatedSharpenedNormal, float facing, vec3 viewPosition, float radius, vec3 lightDir, float givenCurvature) {
  SurfaceShading surface = surfaceNormals(interpolatedNormal, interpolatedSmoothNormal, interpolatedSharpenedNormal, facing);

#if defined(CURVATURE_GIVEN)
  surface.curvature = givenCurvature;
  surface.curvatureValid = true;
#elif defined(USE_CURVATURE)
#ifdef USE_SHARPENING
  float sharpening = lambdaSharp;
#else
  float sharpening = 0.0;
#endif
  // Derivatives are taken here, in uniform control flow, never inside a branch.
  CurvatureEstimate estimate = meanCurvature(viewPosition, surface.shadedNormal, radius, sharpening);
  surface.curvature = estimate.value;
  surface.curvatureValid = estimate.valid;
#ifdef MEASURE_PROBE
  surface.curvatureOfNormal = meanCurvature(viewPosition, surface.normal, radius, 0.0).value;
#endif
#endif

  // exp(P), once for all the terms of the style (1: P = 0, no scaling)
  float expP = 1.0;
#ifdef USE_REFLECTANCE_SCALING
  surface.curvatureP = curvatureMapping(surface.curvature);
  expP = expOfCurvatureMapping(surface.curvatureP);
#endif

  vec3 n = surface.shadedNormal;
  vec3 viewDirection = safeNormalize(-viewPosition, vec3(0.0, 0.0, 1.0));
#if defined(STYLE_LAMBERT)
  surface.color = lambertShading(n, lightDir);
#elif defined(STYLE_BLINN_PHONG)
  surface.color = blinnPhongShading(n, lightDir, viewDirection, expP);
#elif defined(STYLE_TOON)
  surface.color = toonShading(n, lightDir, viewDirection, expP);
#elif defined(STYLE_GOOCH)
  surface.color = goochShading(n, lightDir, viewDirection, expP);
#elif defined(STYLE_NORMAL_VIEW)
  surface.color = 0.5 * n + 0.5;
#elif defined(STYLE_MASK_VIEW)
  surface.color = maskColor(surface.normal, surface.smoothedNormal);
#elif defined(STYLE_CURVATURE_VIEW)
  surface.color = divergingColor(surface.curvature / curvatureRange);
#elif defined(STYLE_RADIANCE_SCALING)
  RadianceCurvature radiance = radianceScalingNeighbourhood();
  surface.peerCurvature = radianceCompressed(radiance, radianceEnhancement);
  if (radianceLitSpheres > 0.5) {
    vec3 spheres = radianceLitSphereBlend(n, lightDir, radiance);
    surface.peerFactor = radianceWarp(length(spheres), surface.peerCurvature);
    surface.color = spheres * surface.peerFactor;
  } else {
    surface.peerFactor = radianceWarp(max(dot(n, lightDir), 0.0), surface.peerCurvature);
    surface.color = radianceScalingShading(n, lightDir, surface.peerCurvature);
  }
#elif defined(STYLE_SCREEN_SPACE_CAVITY)
  surface.peerCurvature = screenSpaceCavity();
  // valleys above 1.19 make c < -1; Blender's framebuffer then clamps the colour to 0, so do we
  surface.peerFactor = max(surface.peerCurvature + 1.0, 0.0);
  surface.color = blinnPhongShading(n, lightDir, viewDirection, expP) * surface.peerFactor;
#elif defined(STYLE_EXAGGERATED_SHADING)
  vec3 scaleNormals[EXAGGERATED_SCALES];
  exaggeratedNormals(scaleNormals, n, interpolatedSmoothNormal, facing);
  vec2 shade = exaggeratedShade(scaleNormals, lightDir);
  surface.peerCurvature = shade.x; // the shade c
  surface.peerFactor = shade.y;    // n_0 . l_0
  surface.color = shade.x * diffuseColor;
#elif defined(STYLE_MATCAP)
  surface.color = matcapShading(n);
#endif
  return surface;
}
