// safeNormalize(v, fallback) and safePow(x, e). in0.xyz = v, in1.xyz = fallback,
// in2.x = x, in2.y = e. out = (safeNormalize(v, fallback), safePow(x, e))
#include "chunks/common.glsl"

vec4 kernel(vec4 in0, vec4 in1, vec4 in2, vec4 in3) {
  return vec4(safeNormalize(in0.xyz, in1.xyz), safePow(in2.x, in2.y));
}
