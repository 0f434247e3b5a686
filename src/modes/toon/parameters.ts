/** The cartoon style's quantisation and colours (Eq. 13 and the seed's bands). */
import { color, num } from '../../settings/parameterSpec.ts';

const seed = { fromSeed: true, perSide: true } as const;

export const TOON_PARAMETERS = {
  toonQ: num('Toon', 'Q', 1, 16, 1, { default: 4, unit: 'levels', ...seed }),
  toonR: num('Toon', 'r', 0.05, 4, 0.05, { default: 0.9, ...seed }),
  toonAmbientWeight: num('Toon', 'ambient weight', 0, 1, 0.01, { default: 0.1, ...seed }),
  toonDiffuseWeight: num('Toon', 'diffuse weight', 0, 1, 0.01, { default: 0.9, ...seed }),
  toonBand1: num('Toon', 'band 1 above', 0, 2, 0.01, { default: 0.95, uniform: { vector: 'toonBands', component: 0 }, ...seed }),
  toonBand2: num('Toon', 'band 2 above', 0, 2, 0.01, { default: 0.5, uniform: { vector: 'toonBands', component: 1 }, ...seed }),
  toonBand3: num('Toon', 'band 3 above', 0, 2, 0.01, { default: 0.25, uniform: { vector: 'toonBands', component: 2 }, ...seed }),
  toonColor1: color('Toon', 'colour 1', { default: '#ffcc66', ...seed }),
  toonColor2: color('Toon', 'colour 2', { default: '#998033', ...seed }),
  toonColor3: color('Toon', 'colour 3', { default: '#66661a', ...seed }),
  toonColor4: color('Toon', 'colour 4', { default: '#331a1a', ...seed }),
} as const;
