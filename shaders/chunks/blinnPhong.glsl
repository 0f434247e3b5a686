// Lambert and Blinn-Phong (paper Eq. 12). rho_a = 1, rho_d = n'.l, rho_s = (n'.h)^shininess.
// The enhanced form replaces each intensity rho_j by G(rho_j, P) (SCALED), so with P = 0
// it is exactly the plain style.

uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 specularColor;

vec3 lambertShading(vec3 normal, vec3 lightDirection) {
  float rhoD = max(dot(normal, lightDirection), 0.0);
  return ka * ambientColor + kd * rhoD * diffuseColor;
}

float blinnPhongSpecular(vec3 normal, vec3 lightDirection, vec3 viewDirection) {
  if (dot(normal, lightDirection) <= 0.0) return 0.0;
  // l = -v leaves no halfway vector: the normal stands in (rho_s = 1 where n.l > 0).
  vec3 halfway = safeNormalize(lightDirection + viewDirection, normal);
  // n.h of unit vectors can round to 1 + 2^-23, and that to a huge power overflows.
  return safePow(clamp(dot(normal, halfway), 0.0, 1.0), shininess);
}

vec3 blinnPhongShading(vec3 normal, vec3 lightDirection, vec3 viewDirection) {
  // rho_a = 1 and G(1, P) = 1 exactly (reflectanceScaling.glsl), so the ambient term skips G.
  float rhoD = max(dot(normal, lightDirection), 0.0);
  float rhoS = blinnPhongSpecular(normal, lightDirection, viewDirection);
  return ka * ambientColor + kd * SCALED(rhoD) * diffuseColor + ks * SCALED(rhoS) * specularColor;
}
