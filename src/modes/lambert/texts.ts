/**
 * Lambert's texts, which the first frame does not need (src/modes/texts.ts): where it
 * comes from, and its parameters' tooltips and when they act (settings/parameterPanel.ts).
 */
import type { StyleTexts } from '../styleTexts.ts';

export const LAMBERT_TEXTS: StyleTexts = {
  style: 'lambert',
  source: 'the seed (Lambert 1760)',
  colours: () => 'grey diffuse shading: brighter where the surface faces the light',
  equations: (_settings, { v, sub, rhoD }) => ({
    lines: [rhoD, ['I = ', v('ka'), '\u00B7L', sub('a'), ' + ', v('kd'), '\u00B7', '\u03C1', sub('d'), '\u00B7L', sub('d')]],
    notes: [],
  }),
  // Blinn-Phong's parameters it reads, so the panel shows them
  uses: ['ka', 'kd', 'ambientColor', 'diffuseColor'],
  parameters: {},
};
