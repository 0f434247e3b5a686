// Lambert and Blinn-Phong (paper Eq. 12). rho_a = 1, rho_d = n'.l, rho_s = (n'.h)^shininess.
// The enhanced form replaces each intensity rho_j by G(rho_j, P) (SCALED, given expP = exp(P)), so with P = 0
// it is exactly the plain style.

uniform float ka;
uniform float kd;
uniform float ks;
uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 specularColor;

#include "chunks/specularLobe.glsl"

vec3 lambertShading(vec3 normal, vec3 lightDirection) {
  float rhoD = max(dot(normal, lightDirection), 0.0);
  return ka * ambientColor + kd * rhoD * diffuseColor;
}

vec3 blinnPhongShading(vec3 normal, vec3 lightDirection, vec3 viewDirection, float expP) {
  // rho_a = 1 and G(1, P) = 1 exactly (reflectanceScaling.glsl), so the ambient term skips G.
  float rhoD = max(dot(normal, lightDirection), 0.0);
  float rhoS = blinnSpecular(normal, lightDirection, viewDirection);
  return ka * ambientColor + kd * SCALED(rhoD, expP) * diffuseColor + ks * SCALED(rhoS, expP) * specularColor;
}

// The styles' colours (shadeSurface.glsl calls the one of the variant's style).
void shadeLambert(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = lambertShading(surface.shadedNormal, inputs.lightDir);
}

void shadeBlinnPhong(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = blinnPhongShading(surface.shadedNormal, inputs.lightDir, inputs.viewDirection, inputs.expP);
}
