/**
 * The screen-space cavity's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';
import { screenSpaceCavityEquations } from './equations.ts';
import type { SCREEN_SPACE_CAVITY_PARAMETERS } from './parameters.ts';

export const SCREEN_SPACE_CAVITY_TEXTS: StyleTexts<typeof SCREEN_SPACE_CAVITY_PARAMETERS> = {
  style: 'screen-space-cavity',
  source: "Blender's Workbench curvature",
  colours: () => 'ridges lightened and cavities darkened from the on-screen normals (cavity shading)',
  equations: screenSpaceCavityEquations,
  // Blinn-Phong's parameters it reads, so the panel shows them
  uses: ['ka', 'kd', 'ambientColor', 'diffuseColor', 'ks', 'specularColor', 'shininess'],
  probe: { peer: { curvature: 'c, cavity curvature', factor: 'c + 1, its factor on the colour' } },
  parameters: {
    cavityRidge: {
      help: "Screen-space cavity (Blender's Workbench curvature): how much ridges brighten; enters as 0.5 / ridge^2, the soft clamp of the 4-tap normal difference. 0 = none.",
    },
    cavityValley: {
      help: 'Screen-space cavity: how much valleys darken; enters as 0.7 / valley^2. 0 = none.',
    },
  },
};
