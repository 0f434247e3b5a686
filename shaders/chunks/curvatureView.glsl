// The curvature view: k (of n' in the enhanced mode) in the diverging colour map, blue
// concave at -curvatureRange, grey flat, red convex at +curvatureRange.

void shadeCurvatureView(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = divergingColor(surface.curvature / curvatureRange);
}
