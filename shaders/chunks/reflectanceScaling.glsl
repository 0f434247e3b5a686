// Curvature-based reflectance scaling (paper Eq. 8).
//   P(k)    = (lambda_c |k|)^alpha
//   G(d, P) = d / (exp(P) (1 - d) + d)
// G(d, 0) = d, G(0, P) = 0, G(1, P) = 1. Written as d / (d + (1 - d) exp(P)) with P
// capped at 80: exp(80) ~ 5.5e34 is finite in float, so d = 1 gives 1 instead of
// inf * 0 = NaN, and the cap changes nothing that float can represent. NaN delta or P
// give delta's clamp and G = d (see tests/e2e/stability.spec.ts, which shows the naive
// form's NaN next to this one on the GPU).

uniform float lambdaCurv;
uniform float alpha;

float expOfCurvatureMapping(float P) {
  return P > 0.0 ? exp(min(P, 80.0)) : 1.0;
}

// CURVATURE_MAPPING_SQUARE (alpha 2, the default) and CURVATURE_MAPPING_LINEAR (alpha 1) are
// variants, not branches: pow is exp2(alpha log2 x), and a CPU rasteriser (SwiftShader) runs
// every side of a branch, so a branch on alpha would still pay for it.
float curvatureMapping(float curvature) {
  float scaled = lambdaCurv * abs(curvature);
  if (!(scaled > 0.0)) return 0.0;
#if defined(CURVATURE_MAPPING_SQUARE)
  return scaled * scaled;
#elif defined(CURVATURE_MAPPING_LINEAR)
  return scaled;
#else
  return pow(scaled, alpha);
#endif
}

// G from exp(P) already computed (expOfCurvatureMapping): every term of a style shares one
// P, so the body (chunks/shadeSurface.glsl) runs exp once per fragment and passes the
// styles exp(P), not once per term.
float reflectanceScalingFromExp(float delta, float expP) {
  // clamp() and min() are undefined for NaN in GLSL; these comparisons map NaN to 0.
  float d = delta > 0.0 ? min(delta, 1.0) : 0.0;
  if (!(expP > 1.0)) return d; // G(d, 0) = d exactly, so enhancement off is the plain style
  return d / (d + (1.0 - d) * expP);
}

float reflectanceScaling(float delta, float P) {
  return reflectanceScalingFromExp(delta, expOfCurvatureMapping(P));
}
