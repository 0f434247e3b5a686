/** The cavity's ridge and valley factors: Blender's Workbench curvature defaults. */
import { num } from '../../settings/parameterSpec.ts';

export const SCREEN_SPACE_CAVITY_PARAMETERS = {
  cavityRidge: num('Peer methods', 'cavity ridge', 0, 2, 0.01, { default: 1, perSide: true }),
  cavityValley: num('Peer methods', 'cavity valley', 0, 2, 0.01, { default: 1, perSide: true }),
} as const;
