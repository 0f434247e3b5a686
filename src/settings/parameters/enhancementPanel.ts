/** The enhancement's tooltips, and which sides' pictures each acts on (needs n_s, G, curvature). */
import type { PanelDeclarations } from '../parameterPanel.ts';
import type { ENHANCEMENT_PARAMETERS } from './enhancement.ts';

export const ENHANCEMENT_PANEL: PanelDeclarations<typeof ENHANCEMENT_PARAMETERS> = {
  sigma: {
    help: "Width of the Gaussian that smooths the normal field (Eq. 5), measured on the surface, in per cent of the model radius: the same shape is enhanced alike at any tessellation. 0 = the seed's one-ring average.",
    actsOn: (side) => side.sharpens,
  },
  detailSigma: {
    help: "Detail floor: n is first smoothed by a narrow Gaussian of this width (per cent of the model radius), so the mask becomes the band n_sigma0 - n_s and detail finer than sigma_0 (a scan's noise) is not sharpened. 0 = the paper's mask n - n_s.",
    actsOn: (side) => side.sharpens,
  },
  lambdaSharp: {
    help: "Unsharp-mask strength (Eq. 6): n' = normalize(n + lambda (n - n_s)). Negative values smooth.",
    actsOn: (side) => side.sharpens,
  },
  lambdaCurv: {
    help: 'Curvature mapping scale (Eq. 8): P = (lambda |k|)^alpha, k the dimensionless mean curvature.',
    // linked: lambda sharpen is used for the curvature mapping too
    actsOn: (side) => (side.scaled ? (side.settings.linkLambdas ? 'disabled' : 'shown') : 'hidden'),
  },
  linkLambdas: {
    help: 'Use lambda sharpen for the curvature mapping too, as the seed did.',
    actsOn: (side) => side.scaled,
  },
  alpha: {
    help: 'Curvature mapping exponent (Eq. 8): P = (lambda |k|)^alpha.',
    actsOn: (side) => side.scaled,
  },
  curvatureMethod: {
    help: "vertex (default): per-vertex curvature tensors (Rusinkiewicz 2004) of n and of n_s, computed in the Worker and interpolated; the curvature of n' is (1 + lambda) K(n) - lambda K(n_s), so it is smooth across pixels and triangles and lambda costs nothing to drag. shape-operator: H = trace(G^-1 B)/2 from dFdx/dFdy of view position and normal, one pass (constant over each 2x2 pixel quad and each triangle). hessian: the paper's image-space method, Sobel derivatives of a depth-gradient pass. vertex-exact: the vertex tensor of the sharpened vertex normals normalize(n + lambda (n - n_s)), recomputed in the Worker for each lambda and sigma (the reference the vertex default approximates). seed: the student's screen-space heuristic (depends on resolution, field of view and distance; clamped to [-1, 1]). All but seed give mean curvature x model radius.",
    actsOn: (side) => side.curvature,
  },
  hessianForeshortening: {
    help: 'Pass 1 of the hessian method stores g = -n.xy / n.z^f: f = 1 is the depth gradient (the paper), f = 0 the projected normal (exact under orthographic projection), MeshLab uses 0.4.',
    actsOn: (side) => side.curvature && side.settings.curvatureMethod === 'hessian',
  },
  curvatureRange: {
    help: 'Curvature value shown at the ends of the colour map (dimensionless: mean curvature x model radius).',
    actsOn: (side) => side.style.showsCurvature === true,
  },
  reflectanceScaling: {
    help: 'Which enhanced styles apply the reflectance scaling G. The seed applied it in Blinn-Phong only.',
    actsOn: (side) => side.reflectanceScaling,
  },
};
