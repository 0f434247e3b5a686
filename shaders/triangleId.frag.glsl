// measure('triangle'): (triangle id, view depth / L, 0, 1). flat: one id per triangle, exact below 2^24.
layout(location = 0) out highp vec4 fragColor;

flat in float vTriangleId;
in float vViewDepth;

void main() {
  fragColor = vec4(vTriangleId, vViewDepth, 0.0, 1.0);
}
