// measure('triangle'): a de-indexed copy of the mesh, each corner carrying its triangle's id.
uniform float modelRadius; // view-space units per model radius

in float triangleId;
flat out float vTriangleId;
out float vViewDepth; // view depth / L

void main() {
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  vTriangleId = triangleId;
  vViewDepth = -viewPosition.z / modelRadius;
  gl_Position = projectionMatrix * viewPosition;
}
