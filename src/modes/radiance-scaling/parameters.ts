/** Radiance scaling's enhancement and its lit-sphere mode, as MeshLab ships them (its defaults). */
import { flag, num } from '../../settings/parameterSpec.ts';

export const RADIANCE_SCALING_PARAMETERS = {
  radianceEnhancement: num('Peer methods', 'radiance enhancement', 0, 1, 0.01, { default: 0.5, perSide: true }),
  radianceInvert: flag('Peer methods', 'radiance invert', { default: false, perSide: true, uniform: 'sign' }),
  // Lambertian, which the comparison with the paper needs; MeshLab opens with two lit spheres
  radianceLitSpheres: flag('Peer methods', 'radiance lit spheres', { default: false, perSide: true, uniform: 'float' }),
  radianceTransition: num('Peer methods', 'radiance transition', 0, 1, 0.01, { default: 0.5, perSide: true }),
} as const;
