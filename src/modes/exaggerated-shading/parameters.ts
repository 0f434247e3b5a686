/**
 * The parameters of exaggerated shading (Rusinkiewicz, Burns & DeCarlo 2006). The paper is
 * silent on defaults; these are ours (docs/methods-compared.md says why).
 */
import { num } from '../../settings/parameterSpec.ts';

/**
 * Exaggerated shading reads one normal attribute and one varying per scale. Its pixel-probe
 * variant also reads position, normal, n_s and two vertex curvatures (13 attributes of
 * WebGL2's guaranteed 16 at 8 scales) and passes 5 more varying vectors (13 of 15); more
 * scales are clamped to this.
 */
export const MAX_EXAGGERATED_SCALES = 8;

// sigma 0.7 ... 22 % of the model radius (0.5 ... 16 mean edge lengths of bumpy, the old default):
// the finest relief of the scans stays
export const EXAGGERATED_SHADING_PARAMETERS = {
  exaggeratedScales: num('Peer methods', 'exaggerated scales', 1, MAX_EXAGGERATED_SCALES, 1, {
    default: 6,
    perSide: true,
    uniform: 'none',
  }),
  exaggeratedSigma0: num('Peer methods', 'exaggerated sigma_0', 0, 4, 0.05, { default: 0.7, unit: '% radius', perSide: true }),
  exaggeratedContribution: num('Peer methods', 'exaggerated contribution b', -2, 1, 0.1, { default: 0, perSide: true }),
  exaggeration: num('Peer methods', 'exaggeration a', 0, 1000, 0.5, { default: 8, perSide: true }),
} as const;
