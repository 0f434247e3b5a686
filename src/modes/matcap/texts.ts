/** The MatCap's texts (src/modes/texts.ts): its source, what its colours mean, its formula and its parameters' tooltips. */
import type { StyleTexts } from '../styleTexts.ts';
import type { MATCAP_PARAMETERS } from './parameters.ts';

export const MATCAP_TEXTS: StyleTexts<typeof MATCAP_PARAMETERS> = {
  style: 'matcap',
  source: 'Sloan et al. 2001, "The lit sphere"; the clay MatCaps of sculpting tools',
  colours: () => 'a painted sphere seen on the surface: the centre colour where it faces you, the rim colour where it turns away',
  equations: (settings, { v, sup }) => ({
    lines: [
      ['t = max(n.z, 0)', sup(v('matcapFalloff')), ' (n in view space)'],
      [`I = mix(rim, centre, t) + ${v('matcapHighlight')}·max(n·h`, ', 0)', sup('40'), ', h = normalize(−0.4, 0.5, 1)'],
    ],
    notes: ['A lit sphere (Sloan et al. 2001), painted in the shader: it turns with the camera; the light does not act on it.'],
  }),
  parameters: {
    matcapCentre: { help: 'MatCap: the colour of the painted sphere where the surface faces the viewer (n = (0, 0, 1) in view space).' },
    matcapRim: { help: 'MatCap: the colour at the silhouette, where the surface turns away from the viewer (n.z = 0).' },
    matcapFalloff: {
      help: 'MatCap: the exponent f in t = max(n.z, 0)^f that mixes rim and centre; above 1 the centre colour gathers in the middle, below 1 it spreads to the rim.',
    },
    matcapHighlight: {
      help: 'MatCap: the strength of a highlight painted up and to the left of the centre, fixed to the view like the rest of the sphere. 0 = none.',
    },
  },
};
