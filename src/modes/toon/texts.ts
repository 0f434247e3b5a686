/**
 * Toon's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';
import { toonEquations } from './equations.ts';
import type { TOON_PARAMETERS } from './parameters.ts';

export const TOON_TEXTS: StyleTexts<typeof TOON_PARAMETERS> = {
  style: 'toon',
  source: 'Eq. 13 of the paper (cartoon shading)',
  colours: (s) => `cartoon shading: ${s.toonQ} flat bands of colour, lighter where the surface faces the light`,
  equations: toonEquations,
  // Blinn-Phong's parameters it reads, so the panel shows them
  uses: ['shininess'],
  probe: { delta: 'δ_d, quantised' },
  parameters: {
    toonQ: {
      help: 'Cartoon quantisation (Eq. 13): delta_d = floor(0.5 + Q rho_d^r) / Q.',
    },
    toonR: {
      help: 'Cartoon exponent r (Eq. 13): delta_d = floor(0.5 + Q rho_d^r) / Q.',
    },
    toonAmbientWeight: {
      help: 'Weight of delta_a in the toon intensity (the seed: 0.1).',
    },
    toonDiffuseWeight: {
      help: 'Weight of delta_d in the toon intensity (the seed: 0.9).',
    },
    toonBand1: {
      help: 'Intensity above which the first toon colour is used.',
    },
    toonBand2: {
      help: 'Intensity above which the second toon colour is used.',
    },
    toonBand3: {
      help: 'Intensity above which the third toon colour is used; the fourth below.',
    },
    toonColor1: {
      help: 'Toon colour c_1: where the toon intensity i is above band 1 (Eq. 13).',
    },
    toonColor2: {
      help: 'Toon colour c_2: where i is above band 2.',
    },
    toonColor3: {
      help: 'Toon colour c_3: where i is above band 3.',
    },
    toonColor4: {
      help: 'Toon colour c_4: where i is at or below band 3.',
    },
  },
};
