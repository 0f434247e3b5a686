/**
 * Exaggerated shading's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';
import { exaggeratedShadingEquations } from './equations.ts';
import { MAX_EXAGGERATED_SCALES, type EXAGGERATED_SHADING_PARAMETERS } from './parameters.ts';

export const EXAGGERATED_SHADING_TEXTS: StyleTexts<typeof EXAGGERATED_SHADING_PARAMETERS> = {
  style: 'exaggerated-shading',
  source: 'Rusinkiewicz, Burns & DeCarlo 2006',
  colours: () => 'light exaggerated at several scales of detail, so small relief shows (exaggerated shading)',
  equations: exaggeratedShadingEquations,
  // its colour is its shade times L_d
  uses: ['diffuseColor'],
  probe: {
    peer: { curvature: 'c = 0.5 + 0.5 Σ k_i clamp(a n_i·l_i), the shade', factor: 'n_0·l_0, the finest scale against its light ⟂ n_1' },
    uses: "its own normals n_i at several scales and c; n_s, n', k, P and G above are the paper's at this pixel, for comparison",
  },
  parameters: {
    exaggeratedScales: {
      help: `Exaggerated shading (Rusinkiewicz et al. 2006): how many scales of normals n_i, smoothed at sigma_i = 2^i sigma_0. At most ${MAX_EXAGGERATED_SCALES}: one vertex attribute each, and WebGL2 guarantees 16 (more are clamped). The smoothing costs about as much as one smoothing at the coarsest scale: 2x more per added scale.`,
    },
    exaggeratedSigma0: {
      help: "Exaggerated shading: the finest scale sigma_0, in per cent of the model radius (the same surface Gaussian as the paper's sigma); scale i is smoothed at 2^i sigma_0. 0 = no smoothing: every scale is the shading normal n, so 1 scale with a = 1 is the unexaggerated 0.5 + 0.5 n . l.",
    },
    exaggeratedContribution: {
      help: 'Exaggerated shading: the weight of scale i is k_i proportional to sigma_i^b, normalised to sum 1. 0 = all scales alike; negative b favours fine detail, positive the overall shape (the paper shows b = 1, 0, -1, -2).',
    },
    exaggeration: {
      help: 'Exaggerated shading: the contrast a in 0.5 + 0.5 sum_i k_i clamp(a n_i . l_i, -1, 1); large a turns each scale into a two-tone step. 0 = flat grey.',
    },
  },
};
