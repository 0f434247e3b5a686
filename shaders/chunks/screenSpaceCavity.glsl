// Screen-space cavity: the viewport curvature of Blender's Workbench (and Babylon's
// ScreenSpaceCurvature). Four taps of the view normal at +-1 px times the pixel ratio. The
// difference taken is n.x across the horizontal taps plus n.y across the vertical ones: the
// divergence of the projected normal, which is 2H x the step for a surface facing the
// viewer (Babylon's port takes n.z vertically, which is 0 to first order on such a surface).
// The pre-pass stored g = -n.xy (f = 0). Soft-clamped, then the colour is scaled by c + 1.
#include "chunks/normalBuffer.glsl"

uniform float cavityRidge;  // Blender's ridge factor; enters as 0.5 / ridge^2
uniform float cavityValley; // valley factor; 0.7 / valley^2

// Blender's soft clamp: c (1 - c control) up to its maximum 0.25 / control at c = 0.5 / control.
float cavitySoftClamp(float difference, float control) {
  return difference < 0.5 / control ? difference * (1.0 - difference * control) : 0.25 / control;
}

float screenSpaceCavity() {
  ivec2 centre = ivec2(gl_FragCoord.xy);
  int step = max(1, int(floor(pixelRatio + 0.5)));
  vec4 up = normalBufferAt(centre + ivec2(0, step));
  vec4 down = normalBufferAt(centre - ivec2(0, step));
  vec4 right = normalBufferAt(centre + ivec2(step, 0));
  vec4 left = normalBufferAt(centre - ivec2(step, 0));
  // a tap off the model (background, or past the silhouette): no curvature, no outline
  if (normalBufferAt(centre).w < 0.5 || min(min(up.w, down.w), min(right.w, left.w)) < 0.5) return 0.0;
  float difference = -(up.y - down.y) - (right.x - left.x); // g = -n.xy
  if (difference < 0.0) {
    if (!(cavityValley > 0.0)) return 0.0;
    return -2.0 * cavitySoftClamp(-difference, 0.7 / (cavityValley * cavityValley));
  }
  if (!(cavityRidge > 0.0)) return 0.0;
  return 2.0 * cavitySoftClamp(difference, 0.5 / (cavityRidge * cavityRidge));
}

// Blinn-Phong times c + 1.
void shadeScreenSpaceCavity(inout SurfaceShading surface, StyleInputs inputs) {
  surface.peerCurvature = screenSpaceCavity();
  // valleys above 1.19 make c < -1; Blender's framebuffer then clamps the colour to 0, so do we
  surface.peerFactor = max(surface.peerCurvature + 1.0, 0.0);
  surface.color = blinnPhongShading(surface.shadedNormal, inputs.lightDir, inputs.viewDirection, inputs.expP) * surface.peerFactor;
}
