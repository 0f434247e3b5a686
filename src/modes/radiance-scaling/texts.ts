/**
 * Radiance scaling's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';
import { radianceScalingEquations } from './equations.ts';
import type { RADIANCE_SCALING_PARAMETERS } from './parameters.ts';

export const RADIANCE_SCALING_TEXTS: StyleTexts<typeof RADIANCE_SCALING_PARAMETERS> = {
  style: 'radiance-scaling',
  source: 'Vergne et al. 2010, MeshLab',
  colours: () => 'shading made brighter on convex and darker in concave parts (radiance scaling)',
  equations: radianceScalingEquations,
  // Blinn-Phong's parameters it reads, so the panel shows them
  uses: ['ka', 'kd', 'ambientColor', 'diffuseColor'],
  probe: { peer: { curvature: 'c, radiance-scaling curvature', factor: 'σ(ρ_d, c), its scaling of ρ_d' } },
  parameters: {
    radianceEnhancement: {
      help: 'Radiance scaling (Vergne et al. 2010, as MeshLab ships it): the curvature -(h_xx + h_yy)/2 of the gradient buffer g = -n.xy / n.z^0.4 is compressed to tanh(15 e k / 3.116); 0 = plain Lambert. MeshLab: 0.5.',
    },
    radianceInvert: {
      help: 'Radiance scaling with the curvature negated: concave regions are brightened instead of convex ones.',
    },
    radianceLitSpheres: {
      help: "Radiance scaling shades with two lit spheres (MeshLab's lit-sphere mode) instead of Lambert: a warm one where the surface is convex, a cool one where it is concave, blended by curvature, then scaled. Ours are drawn in the shader, lit by the app's light.",
    },
    radianceTransition: {
      help: 'Radiance scaling, lit spheres: how sharply the blend turns from the concave to the convex sphere, as the enhancement of a second curvature compression; 0 = an even blend everywhere. MeshLab: 0.5.',
      actsOn: (side) => side.settings.radianceLitSpheres,
    },
  },
};
