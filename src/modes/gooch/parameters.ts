/** Gooch's warm and cool tones (Eq. 14). */
import { color, flag, num } from '../../settings/parameterSpec.ts';

const seed = { fromSeed: true, perSide: true } as const;

export const GOOCH_PARAMETERS = {
  goochSurface: color('Gooch', 'surface k_d', { default: '#a6a6a6', ...seed }),
  goochWarm: color('Gooch', 'warm k_yellow', { default: '#4c4c00', ...seed }),
  goochCool: color('Gooch', 'cool k_blue', { default: '#00008c', ...seed }),
  goochA: num('Gooch', 'a (cool)', 0, 1, 0.01, { default: 0.25, ...seed }),
  goochB: num('Gooch', 'b (warm)', 0, 1, 0.01, { default: 0.5, ...seed }),
  goochWarmOnLit: flag('Gooch', 'warm on lit side', { default: true, uniform: 'bool', ...seed }),
} as const;
