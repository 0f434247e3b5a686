// Cartoon shading (paper Eq. 13): delta_d = floor(0.5 + Q rho_d^r) / Q. How the terms
// combine is not given; like the seed: intensity = w_a delta_a + w_d delta_d + delta_s,
// then four colour bands. The enhanced form applies G to each quantised delta before
// banding, so curvature moves band borders and the output stays banded.

uniform float toonQ;
uniform float toonR;
uniform float toonAmbientWeight;
uniform float toonDiffuseWeight;
uniform vec3 toonBands; // descending thresholds
uniform vec3 toonColor1;
uniform vec3 toonColor2;
uniform vec3 toonColor3;
uniform vec3 toonColor4;

#include "chunks/specularLobe.glsl"

// delta_d of n.l, also the pixel probe's delta (chunks/pixelProbe.glsl reads PROBE_DELTA)
float toonDelta(float cosine) {
  return floor(0.5 + toonQ * safePow(max(cosine, 0.0), toonR)) / toonQ;
}
#define PROBE_DELTA toonDelta

vec3 toonShading(vec3 normal, vec3 lightDirection, vec3 viewDirection, float expP) {
  float deltaA = 1.0;
  float deltaD = toonDelta(dot(normal, lightDirection));
  float deltaS = blinnSpecular(normal, lightDirection, viewDirection);
  float intensity = toonAmbientWeight * SCALED(deltaA, expP) + toonDiffuseWeight * SCALED(deltaD, expP) + SCALED(deltaS, expP);
  if (intensity > toonBands.x) return toonColor1;
  if (intensity > toonBands.y) return toonColor2;
  if (intensity > toonBands.z) return toonColor3;
  return toonColor4;
}

void shadeToon(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = toonShading(surface.shadedNormal, inputs.lightDir, inputs.viewDirection, inputs.expP);
}
