/**
 * What each parameter does, in the method's terms: the panel's tooltips and the docs'
 * tables. Beside SETTINGS_SCHEMA (kind, range, label), not in it, so that the viewer's first
 * download, which reads only the ranges, does not carry the texts (issue 14); the type
 * asks for exactly one text per parameter.
 */
import type { ParameterKey } from './Settings.ts';
import { MAX_EXAGGERATED_SCALES } from './modes.ts';

export const SETTINGS_HELP: { readonly [K in ParameterKey]: string } = {
  mode: 'Shading style or diagnostic view (keys 0-9 and L; R, C and X for the peer methods).',
  model:
    'Built-in model. "bumpy" has fine bumps, concavities and convexities at several scales; the others after "bunny" are analytic test shapes with closed-form curvature.',
  tessellation: 'Target triangle count of the analytic shapes (sphere, capsule, torus, ellipsoid, saddle, wave).',
  creases:
    'Keeps the sharp edges of machined parts hard: where two faces meet at more than the crease angle, the normals (and their smoothed version) are not averaged across the edge, so the shading steps there and the enhancement does not blur it. auto: only on parts whose sharp edges stand apart from the rest of the surface (a CAD part such as fandisk), never on scans, whose sharp edges are noise; on: at every edge sharper than the crease angle; off: every edge is smoothed over. Changing it prepares the model again.',
  creaseAngle:
    "How sharp an edge must be to stay hard: the angle between the two faces' normals, 0 where the surface is flat, 90 at the edge of a cube. Used when hard edges is auto or on.",
  modelScale: 'Multiplies the model size. Every parameter is in model-relative units, so the picture must not change.',
  upAxis:
    "Which axis of the model points up: y (+Y, glTF's and most formats' convention), z for scans and CAD parts stored Z-up, a minus sign for the opposite direction. The model is rotated; its mesh data stay as loaded.",
  compare:
    'Before and after: a split view with a draggable divider, two views side by side, or their difference. Both sides share the model, camera and light; each has its own mode and parameters (edit the left side with "edit side").',
  compareLeftMode: 'The mode on the left; "auto" is the plain style of the mode on the right (enhanced Gooch -> Gooch).',
  splitPosition: 'Where the split view divides, as a fraction of the width (drag the divider).',
  differenceGain:
    'Difference view: luminance of right minus left, times this gain, on the diverging map (red: the right side is brighter, blue: darker, grey: equal).',
  sigma:
    "Width of the Gaussian that smooths the normal field (Eq. 5), measured on the surface, in per cent of the model radius: the same shape is enhanced alike at any tessellation. 0 = the seed's one-ring average.",
  detailSigma:
    "Detail floor: n is first smoothed by a narrow Gaussian of this width (per cent of the model radius), so the mask becomes the band n_sigma0 - n_s and detail finer than sigma_0 (a scan's noise) is not sharpened. 0 = the paper's mask n - n_s.",
  lambdaSharp: "Unsharp-mask strength (Eq. 6): n' = normalize(n + lambda (n - n_s)). Negative values smooth.",
  lambdaCurv: 'Curvature mapping scale (Eq. 8): P = (lambda |k|)^alpha, k the dimensionless mean curvature.',
  linkLambdas: 'Use lambda sharpen for the curvature mapping too, as the seed did.',
  alpha: 'Curvature mapping exponent (Eq. 8): P = (lambda |k|)^alpha.',
  curvatureMethod:
    "vertex (default): per-vertex curvature tensors (Rusinkiewicz 2004) of n and of n_s, computed in the Worker and interpolated; the curvature of n' is (1 + lambda) K(n) - lambda K(n_s), so it is smooth across pixels and triangles and lambda costs nothing to drag. shape-operator: H = trace(G^-1 B)/2 from dFdx/dFdy of view position and normal, one pass (constant over each 2x2 pixel quad and each triangle). hessian: the paper's image-space method, Sobel derivatives of a depth-gradient pass. vertex-exact: the vertex tensor of the sharpened vertex normals normalize(n + lambda (n - n_s)), recomputed in the Worker for each lambda and sigma (the reference the vertex default approximates). seed: the student's screen-space heuristic (depends on resolution, field of view and distance; clamped to [-1, 1]). All but seed give mean curvature x model radius.",
  hessianForeshortening:
    'Pass 1 of the hessian method stores g = -n.xy / n.z^f: f = 1 is the depth gradient (the paper), f = 0 the projected normal (exact under orthographic projection), MeshLab uses 0.4.',
  curvatureRange: 'Curvature value shown at the ends of the colour map (dimensionless: mean curvature x model radius).',
  reflectanceScaling: 'Which enhanced styles apply the reflectance scaling G. The seed applied it in Blinn-Phong only.',
  radianceEnhancement:
    'Radiance scaling (Vergne et al. 2010, as MeshLab ships it): the curvature -(h_xx + h_yy)/2 of the gradient buffer g = -n.xy / n.z^0.4 is compressed to tanh(15 e k / 3.116); 0 = plain Lambert. MeshLab: 0.5.',
  radianceInvert: 'Radiance scaling with the curvature negated: concave regions are brightened instead of convex ones.',
  radianceLitSpheres:
    "Radiance scaling shades with two lit spheres (MeshLab's lit-sphere mode) instead of Lambert: a warm one where the surface is convex, a cool one where it is concave, blended by curvature, then scaled. Ours are drawn in the shader, lit by the app's light.",
  radianceTransition:
    'Radiance scaling, lit spheres: how sharply the blend turns from the concave to the convex sphere, as the enhancement of a second curvature compression; 0 = an even blend everywhere. MeshLab: 0.5.',
  cavityRidge:
    "Screen-space cavity (Blender's Workbench curvature): how much ridges brighten; enters as 0.5 / ridge^2, the soft clamp of the 4-tap normal difference. 0 = none.",
  cavityValley: 'Screen-space cavity: how much valleys darken; enters as 0.7 / valley^2. 0 = none.',
  ka: 'Ambient weight K_a in Eq. 12: I = K_a G L_a + K_d G(rho_d) L_d + K_s G(rho_s) L_s (G only in the enhanced modes).',
  kd: "Diffuse weight K_d in Eq. 12, of rho_d = max(n'.l, 0); also the Lambert mode's weight.",
  ks: "Specular weight K_s in Eq. 12, of rho_s = (n'.h)^shininess; also the Gooch highlight (Eq. 14).",
  shininess: "Specular exponent: rho_s = (n'.h)^shininess.",
  ambientColor: 'L_a, the ambient light colour in Eq. 12 (and Lambert).',
  diffuseColor: 'L_d, the diffuse light colour in Eq. 12 (and Lambert).',
  specularColor: 'L_s, the specular light colour in Eq. 12 and the Gooch highlight.',
  toonQ: 'Cartoon quantisation (Eq. 13): delta_d = floor(0.5 + Q rho_d^r) / Q.',
  toonR: 'Cartoon exponent r (Eq. 13): delta_d = floor(0.5 + Q rho_d^r) / Q.',
  toonAmbientWeight: 'Weight of delta_a in the toon intensity (the seed: 0.1).',
  toonDiffuseWeight: 'Weight of delta_d in the toon intensity (the seed: 0.9).',
  toonBand1: 'Intensity above which the first toon colour is used.',
  toonBand2: 'Intensity above which the second toon colour is used.',
  toonBand3: 'Intensity above which the third toon colour is used; the fourth below.',
  toonColor1: 'Toon colour c_1: where the toon intensity i is above band 1 (Eq. 13).',
  toonColor2: 'Toon colour c_2: where i is above band 2.',
  toonColor3: 'Toon colour c_3: where i is above band 3.',
  toonColor4: 'Toon colour c_4: where i is at or below band 3.',
  goochSurface: 'Surface colour k_d of Eq. 14, mixed into both tones (shares a and b).',
  goochWarm: 'Warm tone: k_warm = k_yellow + b k_d.',
  goochCool: 'Cool tone: k_cool = k_blue + a k_d.',
  goochA: 'Share a of k_d in the cool tone: k_cool = k_blue + a k_d (Eq. 14).',
  goochB: 'Share b of k_d in the warm tone: k_warm = k_yellow + b k_d (Eq. 14).',
  goochWarmOnLit: 'Gooch 1998 and the seed put warm on lit areas; Eq. 14 read literally puts cool there.',
  lightAzimuth: 'Light direction around the vertical axis, degrees.',
  lightElevation: 'Light direction above the horizontal, degrees.',
  lightFollowsCamera: 'Azimuth and elevation are relative to the view direction, so the light turns with the camera.',
  cameraAzimuth: 'Camera position around the vertical axis through the model centre, degrees (orbit with the mouse).',
  cameraElevation: 'Camera position above the horizontal, degrees.',
  cameraDistance: 'Camera distance from the model centre, in model radii (scroll to zoom).',
  background: 'Colour behind the model (not shaded; also what the difference view compares there).',
  exaggeratedScales: `Exaggerated shading (Rusinkiewicz et al. 2006): how many scales of normals n_i, smoothed at sigma_i = 2^i sigma_0. At most ${MAX_EXAGGERATED_SCALES}: one vertex attribute each, and WebGL2 guarantees 16 (more are clamped). The smoothing costs about as much as one smoothing at the coarsest scale: 2x more per added scale.`,
  exaggeratedSigma0:
    "Exaggerated shading: the finest scale sigma_0, in per cent of the model radius (the same surface Gaussian as the paper's sigma); scale i is smoothed at 2^i sigma_0. 0 = no smoothing: every scale is the shading normal n, so 1 scale with a = 1 is the unexaggerated 0.5 + 0.5 n . l.",
  exaggeratedContribution:
    'Exaggerated shading: the weight of scale i is k_i proportional to sigma_i^b, normalised to sum 1. 0 = all scales alike; negative b favours fine detail, positive the overall shape (the paper shows b = 1, 0, -1, -2).',
  exaggeration:
    'Exaggerated shading: the contrast a in 0.5 + 0.5 sum_i k_i clamp(a n_i . l_i, -1, 1); large a turns each scale into a two-tone step. 0 = flat grey.',
  lesson:
    'A guided lesson: method (the paper step by step), curvature (how it is estimated), methods (the paper against its peers), or the address of a lesson file (docs/lessons.md). Each step sets the view; Esc leaves it and keeps the picture.',
  lessonStep: "The lesson's step, from 1: opening one applies exactly its settings.",
};
