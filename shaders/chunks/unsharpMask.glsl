// The unsharp mask n - n_s (paper Eq. 6) shown on its own, for teaching: grey where n_s
// follows n, coloured where detail finer than sigma bends n away from n_s. The mask is a
// small vector (|n - n_s| < 2, mostly below 0.25), so it is amplified 4x before display.
const float MASK_DISPLAY_GAIN = 4.0;

vec3 maskColor(vec3 normal, vec3 smoothedNormal) {
  return 0.5 + 0.5 * clamp(MASK_DISPLAY_GAIN * (normal - smoothedNormal), -1.0, 1.0);
}

void shadeMaskView(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = maskColor(surface.normal, surface.smoothedNormal);
}
