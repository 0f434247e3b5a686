/**
 * Gooch's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';
import { goochEquations } from './equations.ts';
import type { GOOCH_PARAMETERS } from './parameters.ts';

export const GOOCH_TEXTS: StyleTexts<typeof GOOCH_PARAMETERS> = {
  style: 'gooch',
  source: 'Eq. 14 of the paper (Gooch et al. 1998)',
  colours: () => 'Gooch shading: warm colour where the surface faces the light, cool colour where it turns away',
  equations: goochEquations,
  // Blinn-Phong's parameters it reads, so the panel shows them
  uses: ['ks', 'specularColor', 'shininess'],
  probe: { delta: 't = (1 + n·l)/2' },
  parameters: {
    goochSurface: {
      help: 'Surface colour k_d of Eq. 14, mixed into both tones (shares a and b).',
    },
    goochWarm: {
      help: 'Warm tone: k_warm = k_yellow + b k_d.',
    },
    goochCool: {
      help: 'Cool tone: k_cool = k_blue + a k_d.',
    },
    goochA: {
      help: 'Share a of k_d in the cool tone: k_cool = k_blue + a k_d (Eq. 14).',
    },
    goochB: {
      help: 'Share b of k_d in the warm tone: k_warm = k_yellow + b k_d (Eq. 14).',
    },
    goochWarmOnLit: {
      help: 'Gooch 1998 and the seed put warm on lit areas; Eq. 14 read literally puts cool there.',
    },
  },
};
