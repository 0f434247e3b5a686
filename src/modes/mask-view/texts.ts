/**
 * The mask view's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, what its colours mean and its formula (the shader's, chunks/unsharpMask.glsl).
 */
import type { StyleTexts } from '../styleTexts.ts';

export const MASK_VIEW_TEXTS: StyleTexts = {
  style: 'mask-view',
  source: 'the paper (Eq. 6), shown on its own for teaching',
  colours: () =>
    'the unsharp mask n − n_s as colour: grey where the surface is smooth at the scale sigma, coloured where detail finer than sigma bends it',
  equations: (_settings, { sub, MINUS }) => ({
    lines: [[`RGB = 0.5 + 0.5\u00B7clamp(4(n ${MINUS} n`, sub('s'), `), ${MINUS}1, 1)`, ' (view space; grey: no mask)']],
    notes: [],
  }),
  // it shows the mask itself, not the n' it sharpens with, and is not lit
  probe: { uses: 'n and n_s (the mask n − n_s); not G: the light does not act on it' },
  parameters: {},
};
