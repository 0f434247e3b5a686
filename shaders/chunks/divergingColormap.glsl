// Diverging colour map for signed curvature: concave blue, flat grey, convex red.
// The control points come from src/render/divergingColormap.ts, which the legend uses too.

#define COLORMAP_SIZE 9
uniform vec3 divergingColormap[COLORMAP_SIZE];
uniform float curvatureRange;

vec3 divergingColor(float signedValue) {
  float t = clamp(0.5 + 0.5 * signedValue, 0.0, 1.0) * float(COLORMAP_SIZE - 1);
  int i = int(min(floor(t), float(COLORMAP_SIZE - 2)));
  return mix(divergingColormap[i], divergingColormap[i + 1], t - float(i));
}
