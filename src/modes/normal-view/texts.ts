/**
 * The normal view's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';

export const NORMAL_VIEW_TEXTS: StyleTexts = {
  style: 'normal-view',
  source: 'the seed (a diagnostic view)',
  colours: () => 'the surface direction as colour: red for right, green for up, blue towards you',
  equations: (_settings, { n }) => ({ lines: [[`RGB = 0.5\u00B7${n} + 0.5`, ' (view space)']], notes: [] }),
  parameters: {},
};
