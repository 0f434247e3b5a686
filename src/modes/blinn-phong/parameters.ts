/** Eq. 12's weights and light colours: Blinn-Phong's own, read by Lambert, Gooch, toon and the peer methods too. */
import { color, num } from '../../settings/parameterSpec.ts';

const seed = { fromSeed: true, perSide: true } as const;

export const BLINN_PHONG_PARAMETERS = {
  ka: num('Blinn-Phong', 'Ka', 0, 1, 0.01, { default: 0.1, ...seed }),
  kd: num('Blinn-Phong', 'Kd', 0, 1, 0.01, { default: 0.6, ...seed }),
  ks: num('Blinn-Phong', 'Ks', 0, 1, 0.01, { default: 0.3, ...seed }),
  shininess: num('Blinn-Phong', 'shininess', 0, 1024, 1, { default: 32, ...seed }),
  ambientColor: color('Blinn-Phong', 'ambient colour', { default: '#cce6ff', ...seed }),
  diffuseColor: color('Blinn-Phong', 'diffuse colour', { default: '#ffcc33', ...seed }),
  specularColor: color('Blinn-Phong', 'specular colour', { default: '#ffff1a', ...seed }),
} as const;
