// One triangle that covers the viewport, for image passes. position is in clip space.

out vec2 vUv;

void main() {
  vUv = 0.5 * position.xy + 0.5;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
