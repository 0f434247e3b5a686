/**
 * Blinn-Phong's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';
import { blinnPhongEquations } from './equations.ts';
import type { BLINN_PHONG_PARAMETERS } from './parameters.ts';

export const BLINN_PHONG_TEXTS: StyleTexts<typeof BLINN_PHONG_PARAMETERS> = {
  style: 'blinn-phong',
  source: 'Eq. 12 of the paper (Blinn 1977)',
  colours: () =>
    'diffuse shading with highlights: brighter where the surface faces the light, white highlights where it mirrors the light to you',
  equations: blinnPhongEquations,
  parameters: {
    ka: {
      help: 'Ambient weight K_a in Eq. 12: I = K_a G L_a + K_d G(rho_d) L_d + K_s G(rho_s) L_s (G only in the enhanced modes).',
    },
    kd: {
      help: "Diffuse weight K_d in Eq. 12, of rho_d = max(n'.l, 0); also the Lambert mode's weight.",
    },
    ks: {
      help: "Specular weight K_s in Eq. 12, of rho_s = (n'.h)^shininess; also the Gooch highlight (Eq. 14).",
    },
    shininess: {
      help: "Specular exponent: rho_s = (n'.h)^shininess.",
    },
    ambientColor: {
      help: 'L_a, the ambient light colour in Eq. 12 (and Lambert).',
    },
    diffuseColor: {
      help: 'L_d, the diffuse light colour in Eq. 12 (and Lambert).',
    },
    specularColor: {
      help: 'L_s, the specular light colour in Eq. 12 and the Gooch highlight.',
    },
  },
};
