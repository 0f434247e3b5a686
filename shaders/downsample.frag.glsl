// The still frame's box filter: each canvas pixel is the mean of the 2x2 samples the
// supersampled target holds for it. Both hold display values, and the mean is taken on
// them, as the canvas's own multisampling resolves its samples.
// Drawn with a viewport covering the whole canvas, so gl_FragCoord is the canvas pixel.

layout(location = 0) out highp vec4 fragColor;

uniform sampler2D supersampled;

void main() {
  ivec2 corner = 2 * ivec2(gl_FragCoord.xy);
  vec3 sum = texelFetch(supersampled, corner, 0).rgb
           + texelFetch(supersampled, corner + ivec2(1, 0), 0).rgb
           + texelFetch(supersampled, corner + ivec2(0, 1), 0).rgb
           + texelFetch(supersampled, corner + ivec2(1, 1), 0).rgb;
  fragColor = vec4(0.25 * sum, 1.0);
}
