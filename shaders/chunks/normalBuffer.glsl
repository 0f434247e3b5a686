// The screen-space pre-pass's target (PASS_DEPTH_GRADIENT): per pixel (g.xy, view depth / L,
// coverage), g = -n.xy / n.z^f. Read by the hessian estimator and the peer methods.
#ifndef NORMAL_BUFFER_CHUNK
#define NORMAL_BUFFER_CHUNK
uniform sampler2D depthGradientMap;
uniform float pixelFootprintPerDepth; // 2 tan(fov / 2) / viewport height in pixels
uniform vec2 viewportCentre;          // where the view axis meets the framebuffer, in pixels
uniform float pixelRatio;             // framebuffer pixels per CSS pixel

// The buffer at a pixel; outside the framebuffer it reads as background (coverage 0).
vec4 normalBufferAt(ivec2 pixel) {
  ivec2 size = textureSize(depthGradientMap, 0);
  if (any(lessThan(pixel, ivec2(0))) || any(greaterThanEqual(pixel, size))) return vec4(0.0);
  return texelFetch(depthGradientMap, pixel, 0);
}
#endif
