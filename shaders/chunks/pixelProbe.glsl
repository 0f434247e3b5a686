// The pixel probe: the method's quantities at one pixel, four floats per draw, chosen by
// probeOutput. Its variant always sharpens and scales, so n_s, n', P and G exist for
// every style; delta is the style's diffuse term: rho_d = max(n.l, 0), or what the style's
// chunk defines as PROBE_DELTA(n.l) (toon its quantised delta_d, Gooch its blend weight t).
//   0: (n, 1)            1: (n_s, k of n)        2: (n', k of n')
//   3: (delta of n, delta of n', P, G(delta of n', P))
//   4: (a peer method's c, its factor, 0, 1)

uniform int probeOutput;

float probeDelta(vec3 normal) {
  float cosine = dot(normal, lightDirection);
#ifdef PROBE_DELTA
  return PROBE_DELTA(cosine);
#else
  return max(cosine, 0.0);
#endif
}

vec4 probeValues(vec3 normal, vec3 smoothedNormal, vec3 sharpenedNormal, float curvatureOfNormal, float curvatureOfSharpened, float P, float peerCurvature, float peerFactor) {
  if (probeOutput == 0) return vec4(normal, 1.0);
  if (probeOutput == 4) return vec4(peerCurvature, peerFactor, 0.0, 1.0);
  if (probeOutput == 1) return vec4(smoothedNormal, curvatureOfNormal);
  if (probeOutput == 2) return vec4(sharpenedNormal, curvatureOfSharpened);
  float delta = probeDelta(sharpenedNormal);
  return vec4(probeDelta(normal), delta, P, reflectanceScaling(delta, P));
}
