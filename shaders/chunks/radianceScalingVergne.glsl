// Radiance scaling (Vergne, Pacanowski, Barla, Granier, Schlick, I3D 2010), Lambertian, as
// MeshLab ships it. The pre-pass stored g = -n.xy / max(n.z, 0.01)^0.4 and the view depth.
// Curvature: central differences of g over the 3x3 neighbourhood (pixel units, so features
// are as wide as MeshLab's at any zoom), -(h_xx + h_yy) / 2, tanh-compressed; silhouettes
// are weighted out by log-depth jumps. The scaling (warp) multiplies the cosine term.
#include "chunks/normalBuffer.glsl"

uniform float radianceEnhancement; // e in [0, 1]: the compression's cmax = 15 e
uniform float radianceInvert;      // 1, or -1 to brighten concave regions instead
uniform float radianceLitSpheres;  // 1: MeshLab's two lit spheres instead of Lambert
uniform float radianceTransition;  // the lit spheres' blend: the enhancement of a second compression

// smoothstep(0.96, 0.97, max(1 - |delta log depth|, 0.9)): 1 on the surface, 0 across a jump
float silhouetteWeight(vec4 centre, vec4 neighbour) {
  if (neighbour.w < 0.5) return 0.0; // background
  float jump = abs(log(max(neighbour.z, 1e-30)) - log(max(centre.z, 1e-30)));
  return smoothstep(0.96, 0.97, max(1.0 - jump, 0.9));
}

// The raw curvature -(h_xx + h_yy) / 2 of the 3x3 neighbourhood and its silhouette weight:
// each of MeshLab's two compressions (enhancement, transition) starts from them.
struct RadianceCurvature {
  float curvature;
  float weight; // 0 off the model
};

RadianceCurvature radianceScalingNeighbourhood() {
  ivec2 centre = ivec2(gl_FragCoord.xy);
  vec4 x = normalBufferAt(centre);
  if (x.w < 0.5) return RadianceCurvature(0.0, 0.0);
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
  return RadianceCurvature(-0.5 * ((east.x - west.x) + (north.y - south.y)), weight);
}

// The compressed, silhouette-weighted curvature in [-0.5, 0.5] for an enhancement e; convex > 0.
float radianceCompressed(RadianceCurvature raw, float enhancement) {
  // tanh(k cmax / 3.11622) (MeshLab's tanhmax); the argument capped so tanh stays finite
  float compressed = tanh(clamp(raw.curvature * enhancement * 15.0 / 3.11622, -20.0, 20.0));
  return radianceInvert * compressed * max(raw.weight - 0.5, 0.0);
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

// A lit sphere (matcap) is a shaded sphere indexed by the view normal. MeshLab loads two
// images; ours are drawn here, a warm and a cool material under the app's light, so the
// light controls act as in the other modes. Each channel stays in [0, 1].
vec3 litSphere(vec3 normal, vec3 lightDirection, vec3 base) {
  float diffuse = max(dot(normal, lightDirection), 0.0);
  float highlight = blinnSpecular(normal, lightDirection, vec3(0.0, 0.0, 1.0));
  return base * (0.2 + 0.6 * diffuse) + 0.2 * highlight;
}

// MeshLab's twoLitSphere: the concave and convex spheres blended by the curvature compressed
// with the transition, smoothstep(0.3, 0.7, c_t / 2 + 1/2). MeshLab then scales it by the
// warp of the colour's length. At transition 0 the blend is even everywhere.
vec3 radianceLitSphereBlend(vec3 normal, vec3 lightDirection, RadianceCurvature raw) {
  vec3 convex = litSphere(normal, lightDirection, vec3(0.95, 0.72, 0.42));
  vec3 concave = litSphere(normal, lightDirection, vec3(0.36, 0.5, 0.85));
  float blend = smoothstep(0.3, 0.7, radianceCompressed(raw, radianceTransition) * 0.5 + 0.5);
  return mix(concave, convex, blend);
}

// c, its warp sigma(rho_d, c) and the colour: of the lit spheres, or of Lambert's terms.
void shadeRadianceScaling(inout SurfaceShading surface, StyleInputs inputs) {
  vec3 n = surface.shadedNormal;
  RadianceCurvature radiance = radianceScalingNeighbourhood();
  surface.peerCurvature = radianceCompressed(radiance, radianceEnhancement);
  if (radianceLitSpheres > 0.5) {
    vec3 spheres = radianceLitSphereBlend(n, inputs.lightDir, radiance);
    surface.peerFactor = radianceWarp(length(spheres), surface.peerCurvature);
    surface.color = spheres * surface.peerFactor;
  } else {
    surface.peerFactor = radianceWarp(max(dot(n, inputs.lightDir), 0.0), surface.peerCurvature);
    surface.color = radianceScalingShading(n, inputs.lightDir, surface.peerCurvature);
  }
}
