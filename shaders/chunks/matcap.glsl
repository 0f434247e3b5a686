// MatCap (a lit sphere, Sloan et al. 2001): the colour of a sphere painted in view space,
// read where its normal is the surface's n. Painted here rather than sampled from an image:
// the centre colour where n faces the viewer, the rim colour at the silhouette, and a small
// highlight up and to the left, all fixed to the view (src/modes/matcap/).
uniform vec3 matcapCentre;
uniform vec3 matcapRim;
uniform float matcapFalloff;   // t = max(n.z, 0)^falloff mixes rim (0) and centre (1)
uniform float matcapHighlight; // its weight; 0 = none

vec3 matcapShading(vec3 n) {
  float t = pow(max(n.z, 0.0), matcapFalloff);
  float highlight = pow(max(dot(n, normalize(vec3(-0.4, 0.5, 1.0))), 0.0), 40.0);
  // a paint colour: the highlight whitens it, up to white
  return min(mix(matcapRim, matcapCentre, t) + matcapHighlight * highlight, vec3(1.0));
}

void shadeMatcap(inout SurfaceShading surface, StyleInputs inputs) {
  surface.color = matcapShading(surface.shadedNormal);
}
