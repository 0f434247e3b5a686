/** The painted sphere of the MatCap: its centre and rim colours, how the one turns into the other, and its highlight. */
import { color, num } from '../../settings/parameterSpec.ts';

export const MATCAP_PARAMETERS = {
  // a warm clay, as sculpting tools open with
  matcapCentre: color('MatCap', 'centre colour', { default: '#d9c2a7', perSide: true }),
  matcapRim: color('MatCap', 'rim colour', { default: '#3b2f2a', perSide: true }),
  matcapFalloff: num('MatCap', 'falloff', 0.1, 8, 0.05, { default: 1.2, perSide: true }),
  matcapHighlight: num('MatCap', 'highlight', 0, 1, 0.01, { default: 0.3, perSide: true }),
} as const;
