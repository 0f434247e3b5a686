// The paper's image-space estimator (CURVATURE_METHOD_HESSIAN), included by curvature.glsl.
// Pass 1 (PASS_DEPTH_GRADIENT) stored per pixel g = -n.xy / n.z^f, the view depth / L and
// coverage. Here g is differentiated with 3x3 Sobel filters over the surface's true
// view-space x, y (rebuilt from pixel and depth, so perspective does not bias the step):
// H ~ -div(g) / 2. f = 1 makes g the depth gradient and div(g) the trace of the depth
// Hessian (the paper; exact only where the surface faces the camera); f = 0 makes -g the
// projected normal, whose divergence is 2H exactly for any surface z(x, y). Pixels whose
// 3x3 neighbourhood leaves the model or jumps in depth (a second difference larger than a
// footprint) are rejected.
#include "chunks/normalBuffer.glsl"

CurvatureEstimate hessianCurvature() {
  ivec2 centre = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(depthGradientMap, 0);
  vec4 s[9];
  vec2 viewXY[9];
  for (int k = 0; k < 9; k++) {
    ivec2 pixel = clamp(centre + ivec2(k % 3 - 1, k / 3 - 1), ivec2(0), size - 1);
    s[k] = texelFetch(depthGradientMap, pixel, 0);
    if (s[k].w < 0.5) return CurvatureEstimate(0.0, false);
    // view-space x, y (in model radii) of the surface point this pixel shows
    viewXY[k] = (vec2(pixel) + 0.5 - viewportCentre) * pixelFootprintPerDepth * s[k].z;
  }
  float footprint = s[4].z * pixelFootprintPerDepth;
  float jump = max(max(abs(s[3].z + s[5].z - 2.0 * s[4].z), abs(s[1].z + s[7].z - 2.0 * s[4].z)),
                   max(abs(s[0].z + s[8].z - 2.0 * s[4].z), abs(s[2].z + s[6].z - 2.0 * s[4].z)));
  if (!(jump <= footprint) || !(footprint > 0.0)) return CurvatureEstimate(0.0, false);
  // Sobel derivatives along pixel columns (i) and rows (j) of g and of the view position
  vec4 di = ((vec4(s[2].xy, viewXY[2]) + 2.0 * vec4(s[5].xy, viewXY[5]) + vec4(s[8].xy, viewXY[8]))
           - (vec4(s[0].xy, viewXY[0]) + 2.0 * vec4(s[3].xy, viewXY[3]) + vec4(s[6].xy, viewXY[6]))) / 8.0;
  vec4 dj = ((vec4(s[6].xy, viewXY[6]) + 2.0 * vec4(s[7].xy, viewXY[7]) + vec4(s[8].xy, viewXY[8]))
           - (vec4(s[0].xy, viewXY[0]) + 2.0 * vec4(s[1].xy, viewXY[1]) + vec4(s[2].xy, viewXY[2]))) / 8.0;
  // div g = trace(dg/d(i,j) * (d(x,y)/d(i,j))^-1)
  float det = di.z * dj.w - dj.z * di.w;
  if (!(abs(det) > 1e-6 * footprint * footprint)) return CurvatureEstimate(0.0, false);
  float divergence = (di.x * dj.w - dj.x * di.w + dj.y * di.z - di.y * dj.z) / det;
  return CurvatureEstimate(clamp(-0.5 * divergence, -1e4, 1e4), true);
}
