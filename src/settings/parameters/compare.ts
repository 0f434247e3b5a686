/** The comparison of two sides: its layout, the left side's mode, the divider and the difference's gain. */
import { MODE_IDS } from '../modes.ts';
import { choice, num } from '../parameterSpec.ts';

export const COMPARE_LAYOUTS = ['off', 'split', 'side-by-side', 'difference'] as const;
export const COMPARE_LEFT_MODES = ['auto', ...MODE_IDS] as const;

export const COMPARE_PARAMETERS = {
  compare: choice('Compare', 'compare', COMPARE_LAYOUTS, { default: 'off' }),
  compareLeftMode: choice('Compare', 'left side', COMPARE_LEFT_MODES, { default: 'auto' }),
  splitPosition: num('Compare', 'divider', 0.05, 0.95, 0.01, { default: 0.5 }),
  differenceGain: num('Compare', 'difference gain', 1, 64, 1, { default: 4 }),
} as const;
