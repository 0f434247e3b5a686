// P = curvatureMapping(k) = (lambdaCurv |k|)^alpha (uniforms lambdaCurv, alpha), and G at
// two intensities with that P. in0.x = curvature k, in0.y = delta1, in0.z = delta2.
// out = (P, G(delta1, P), G(delta2, P), 0)
#include "chunks/reflectanceScaling.glsl"

vec4 kernel(vec4 in0, vec4 in1, vec4 in2, vec4 in3) {
  float P = curvatureMapping(in0.x);
  return vec4(P, reflectanceScaling(in0.y, P), reflectanceScaling(in0.z, P), 0.0);
}
