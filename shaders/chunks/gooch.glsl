// Gooch shading (paper Eq. 14). k_cool = k_blue + a k_d, k_warm = k_yellow + b k_d,
// blended by t = (1 + n'.l) / 2. The intensity here is a colour, so G acts on the
// blend weight t: the enhanced form is mix(k_cool, k_warm, G(t, P)), which pulls curved
// regions towards the unlit tone. A Blinn highlight (Ks, shininess) is added, scaled too.

uniform vec3 goochSurface;
uniform vec3 goochWarm;
uniform vec3 goochCool;
uniform float goochA;
uniform float goochB;
uniform bool goochWarmOnLit;
uniform float ks;
uniform vec3 specularColor;

#include "chunks/specularLobe.glsl"

// the blend weight t of n.l, also the pixel probe's delta (chunks/pixelProbe.glsl reads PROBE_DELTA)
float goochLitness(float cosine) {
  return 0.5 * (1.0 + cosine);
}
#define PROBE_DELTA goochLitness

vec3 goochShading(vec3 normal, vec3 lightDirection, vec3 viewDirection, float expP) {
  float litness = goochLitness(dot(normal, lightDirection));
  vec3 coolTone = goochCool + goochA * goochSurface;
  vec3 warmTone = goochWarm + goochB * goochSurface;
  vec3 litTone = goochWarmOnLit ? warmTone : coolTone;
  vec3 unlitTone = goochWarmOnLit ? coolTone : warmTone;
  float rhoS = blinnSpecular(normal, lightDirection, viewDirection);
  return mix(unlitTone, litTone, SCALED(litness, expP)) + ks * SCALED(rhoS, expP) * specularColor;
}

void shadeGooch(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = goochShading(surface.shadedNormal, inputs.lightDir, inputs.viewDirection, inputs.expP);
}
