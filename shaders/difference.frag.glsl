// The comparison's difference view: luminance of the right side minus the left side,
// times a gain, on the diverging map (red: right brighter, blue: darker, grey: equal).
// Both sides hold display values, as the canvas would show them.

layout(location = 0) out highp vec4 fragColor;

in vec2 vUv;

uniform sampler2D leftSide;
uniform sampler2D rightSide;
uniform float differenceGain;

#include "chunks/divergingColormap.glsl"

float displayLuminance(vec3 color) {
  return dot(color, vec3(0.2126, 0.7152, 0.0722));
}

void main() {
  float difference = displayLuminance(texture(rightSide, vUv).rgb) - displayLuminance(texture(leftSide, vUv).rgb);
  fragColor = vec4(divergingColor(differenceGain * difference), 1.0);
}
