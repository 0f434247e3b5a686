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

// What a style's colour reads besides the surface (all in view space).
struct StyleInputs {
  vec3 lightDir;                 // towards the light
  vec3 viewDirection;            // towards the viewer
  float expP;                    // exp(P) for SCALED (1: P = 0, no scaling)
  vec3 interpolatedSmoothNormal; // n_s as interpolated (the test kernel's second scale)
  float facing;                  // +1 front face, -1 back face
};

// The style's chunks and its colour, shadeStyle(surface, inputs): the #if chain over
// STYLE_<STYLE> that src/render/styleChunks.ts writes from the folders' declarations
// (src/modes/<style>/mode.ts, its `chunks`; each defines shade<Style>).
#include "styleChunks"

// n, n_s and n': all that the depth-gradient pass needs. n' arrives interpolated from the
// vertex stage (vertexSharpenedNormal); n and n_s are only formed where USE_ALL_NORMALS asks
// (the pixel probe, the mask view).
SurfaceShading surfaceNormals(vec3 interpolatedNormal, vec3 interpolatedSmoothNormal, vec3 interpolatedSharpenedNormal, float facing) {
  SurfaceShading surface;
  // facing applied before normalising, so a vanished normal falls back towards the viewer
#ifdef USE_SHARPENING
  surface.shadedNormal = safeNormalize(facing * interpolatedSharpenedNormal, vec3(0.0, 0.0, 1.0));
#if defined(USE_ALL_NORMALS)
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

  StyleInputs inputs = StyleInputs(lightDir, safeNormalize(-viewPosition, vec3(0.0, 0.0, 1.0)), expP, interpolatedSmoothNormal, facing);
  shadeStyle(surface, inputs);
  return surface;
}
