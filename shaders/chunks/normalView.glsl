// The normal view: n (n' in the enhanced mode) in view space as a colour, each component
// from [-1, 1] to [0, 1].

void shadeNormalView(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = 0.5 * surface.shadedNormal + 0.5;
}
