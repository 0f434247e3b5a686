// Exaggerated shading (Rusinkiewicz, Burns & DeCarlo, SIGGRAPH 2006), per fragment:
//   c = 0.5 + 0.5 sum_i k_i clamp(a n_i . l_i, -1, 1)
// n_i the normal smoothed at scale i (sigma_i = 2^i sigma_0), l_i the light made perpendicular
// to the next-coarser normal n_{i+1} (the coarsest scale takes the light itself), and
// k_i proportional to sigma_i^b, normalised to sum 1: sigma_0 cancels, k_i ~ 2^(i b).
// The colour is c times the diffuse colour. In the GPU test kernel (CURVATURE_GIVEN) there are
// two scales: n_0 is its normal and n_1 its smoothed normal.
uniform float exaggeration;            // a
uniform float exaggeratedContribution; // b
uniform float exaggeratedSigma0;       // 0: no smoothing, every n_i is n

#ifdef CURVATURE_GIVEN
#undef EXAGGERATED_SCALES
#define EXAGGERATED_SCALES 2
#else
in vec3 vScaleNormal[EXAGGERATED_SCALES];
#endif

// l projected on the plane perpendicular to n and normalised. Where l is within ~0.06 degrees
// of n there is no such direction to speak of: the length fades to 0 there (the term then
// vanishes) instead of flipping or dividing by 0.
vec3 lightPerpendicularTo(vec3 n, vec3 l) {
  vec3 p = l - dot(l, n) * n;
  return p / max(length(p), 1e-3);
}

// n_i turned towards the viewer as n is (facing); a vanished one falls back to n. At
// sigma_0 = 0 every scale is n itself: the Worker's sigma = 0 start is the unweighted one-ring
// normal, not the angle-weighted shading normal n, and unsmoothed must mean n.
void exaggeratedNormals(out vec3 normals[EXAGGERATED_SCALES], vec3 n, vec3 kernelSecondNormal, float facing) {
#ifdef CURVATURE_GIVEN
  normals[0] = n;
  normals[1] = exaggeratedSigma0 == 0.0 ? n : safeNormalize(facing * kernelSecondNormal, n);
#else
  for (int i = 0; i < EXAGGERATED_SCALES; i++) normals[i] = exaggeratedSigma0 == 0.0 ? n : safeNormalize(facing * vScaleNormal[i], n);
#endif
}

// c, and the finest scale's n_0 . l_0 (the probe shows both).
vec2 exaggeratedShade(vec3 normals[EXAGGERATED_SCALES], vec3 l) {
  float total = 0.0;
  float weights = 0.0;
  float finest = 0.0;
  for (int i = 0; i < EXAGGERATED_SCALES; i++) {
    vec3 li = i + 1 < EXAGGERATED_SCALES ? lightPerpendicularTo(normals[min(i + 1, EXAGGERATED_SCALES - 1)], l) : l;
    float nl = dot(normals[i], li);
    if (i == 0) finest = nl;
    float k = exp2(float(i) * exaggeratedContribution);
    total += k * clamp(exaggeration * nl, -1.0, 1.0);
    weights += k;
  }
  return vec2(0.5 + 0.5 * total / weights, finest);
}

void shadeExaggeratedShading(inout SurfaceShading surface, StyleInputs inputs) {
  vec3 scaleNormals[EXAGGERATED_SCALES];
  exaggeratedNormals(scaleNormals, surface.shadedNormal, inputs.interpolatedSmoothNormal, inputs.facing);
  vec2 shade = exaggeratedShade(scaleNormals, inputs.lightDir);
  surface.peerCurvature = shade.x; // the shade c
  surface.peerFactor = shade.y;    // n_0 . l_0
  surface.color = shade.x * diffuseColor;
}
