/**
 * The curvature view's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';

export const CURVATURE_VIEW_TEXTS: StyleTexts = {
  style: 'curvature-view',
  source: 'the seed (a diagnostic view of Eq. 7)',
  colours: (s) =>
    `curvature on a diverging map: red convex, blue concave, grey flat (mean curvature × model radius, full colour at ±${Number(s.curvatureRange.toPrecision(3))})`,
  equations: (_settings, { v, MINUS, curvature }) => ({
    lines: [
      ...curvature,
      [`colour = diverging(k / ${v('curvatureRange')}): blue concave ${MINUS}${v('curvatureRange')}, red convex +${v('curvatureRange')}`],
    ],
    notes: [],
  }),
  parameters: {},
};
