// G(delta, P): the app's stable form next to the paper's literal formula.
// in0.x = delta, in0.y = P.
// out.x = reflectanceScaling(delta, P)            the real chunk
// out.y = delta / (exp(P) (1 - delta) + delta)      Eq. 8 as printed (naive)
// out.z = delta / (delta + (1 - delta) exp(P))      reordered but without the cap on P
#include "chunks/reflectanceScaling.glsl"

vec4 kernel(vec4 in0, vec4 in1, vec4 in2, vec4 in3) {
  float delta = in0.x;
  float P = in0.y;
  float naive = delta / (exp(P) * (1.0 - delta) + delta);
  float uncapped = delta / (delta + (1.0 - delta) * exp(P));
  return vec4(reflectanceScaling(delta, P), naive, uncapped, 0.0);
}
