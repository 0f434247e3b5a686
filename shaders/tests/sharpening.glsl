// n' = sharpenNormal(n, n_s, lambda). in0.xyz = n, in1.xyz = n_s, in2.x = lambda.
// out = (n', |n'|)
#include "chunks/common.glsl"
#include "chunks/sharpening.glsl"

vec4 kernel(vec4 in0, vec4 in1, vec4 in2, vec4 in3) {
  vec3 sharpened = sharpenNormal(in0.xyz, in1.xyz, in2.x);
  return vec4(sharpened, length(sharpened));
}
