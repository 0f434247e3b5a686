/** The comparison's tooltips; each control acts in the layouts that use it. */
import type { PanelDeclarations } from '../parameterPanel.ts';
import type { COMPARE_PARAMETERS } from './compare.ts';

export const COMPARE_PANEL: PanelDeclarations<typeof COMPARE_PARAMETERS> = {
  compare: {
    help: 'Before and after: a split view with a draggable divider, two views side by side, or their difference. Both sides share the model, camera and light; each has its own mode and parameters (edit the left side with "edit side").',
  },
  compareLeftMode: {
    help: 'The mode on the left; "auto" is the plain style of the mode on the right (enhanced Gooch -> Gooch).',
    shownWhen: (settings) => settings.compare !== 'off',
  },
  splitPosition: {
    help: 'Where the split view divides, as a fraction of the width (drag the divider).',
    shownWhen: (settings) => settings.compare === 'split',
  },
  differenceGain: {
    help: 'Difference view: luminance of right minus left, times this gain, on the diverging map (red: the right side is brighter, blue: darker, grey: equal).',
    shownWhen: (settings) => settings.compare === 'difference',
  },
};
