// Radiance scaling (Vergne, Pacanowski, Barla, Granier, Schlick, I3D 2010), Lambertian, as
// MeshLab ships it. The pre-pass stored g = -n.xy / max(n.z, 0.01)^0.4 and the view depth.
// Curvature: central differences of g over the 3x3 neighbourhood (pixel units, so features
// are as wide as MeshLab's at any zoom), -(h_xx + h_yy) / 2, tanh-compressed; silhouettes
// are weighted out by log-depth jumps. The scaling (warp) multiplies the cosine term.
#include "chunks/normalBuffer.glsl"

uniform float radianceEnhancement; // e in [0, 1]: the compression's cmax = 15 e
uniform float radianceInvert;      // 1, or -1 to brighten concave regions instead

// smoothstep(0.96, 0.97, max(1 - |delta log depth|, 0.9)): 1 on the surface, 0 across a jump
float silhouetteWeight(vec4 centre, vec4 neighbour) {
  if (neighbour.w < 0.5) return 0.0; // background
  float jump = abs(log(max(neighbour.z, 1e-30)) - log(max(centre.z, 1e-30)));
  return smoothstep(0.96, 0.97, max(1.0 - jump, 0.9));
}

// The compressed, silhouette-weighted curvature c in [-0.5, 0.5]; convex > 0.
float radianceScalingCurvature() {
  ivec2 centre = ivec2(gl_FragCoord.xy);
  vec4 x = normalBufferAt(centre);
  if (x.w < 0.5) return 0.0;
  float weight = 0.0;
  for (int k = 0; k < 9; k++) {
    if (k == 4) continue;
    weight += silhouetteWeight(x, normalBufferAt(centre + ivec2(k % 3 - 1, k / 3 - 1)));
  }
  weight /= 8.0;
  vec4 east = normalBufferAt(centre + ivec2(1, 0));
  vec4 west = normalBufferAt(centre - ivec2(1, 0));
  vec4 north = normalBufferAt(centre + ivec2(0, 1));
  vec4 south = normalBufferAt(centre - ivec2(0, 1));
  float hxx = east.x - west.x;
  float hyy = north.y - south.y;
  // tanh(k cmax / 3.11622) (MeshLab's tanhmax); the argument capped so tanh stays finite
  float compressed = tanh(clamp(-0.5 * (hxx + hyy) * radianceEnhancement * 15.0 / 3.11622, -20.0, 20.0));
  return radianceInvert * compressed * max(weight - 0.5, 0.0);
}

// The paper's scaling function with alpha = 0.1: 1 at c = 0; for c > 0 it raises bright
// intensities (to 1/exp(-c) at 1) and lowers dark ones, for c < 0 the reverse.
float radianceWarp(float intensity, float curvature) {
  const float a = 0.1;
  float expBeta = exp(-curvature);
  return (a * expBeta + intensity * (1.0 - a - a * expBeta)) / (a + intensity * (expBeta - a - a * expBeta));
}

vec3 radianceScalingShading(vec3 normal, vec3 lightDirection, float curvature) {
  float rhoD = max(dot(normal, lightDirection), 0.0);
  return ka * ambientColor + kd * rhoD * radianceWarp(rhoD, curvature) * diffuseColor;
}
