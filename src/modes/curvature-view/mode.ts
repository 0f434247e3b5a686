/** The curvature view: the mean curvature of n or n' on a diverging colour map (curvatureRange at its ends). */
import type { StyleDeclaration } from '../modeDeclaration.ts';

export const CURVATURE_VIEW = {
  style: 'curvature-view',
  modes: [
    { id: 'curvature', label: 'Curvature', key: '6', enhanced: false },
    { id: 'enhanced-curvature', label: 'Enhanced curvature', key: '7', enhanced: true },
  ],
  chunks: ['divergingColormap.glsl', 'curvatureView.glsl'],
  lit: false,
  showsCurvature: true,
  parameters: {},
} as const satisfies StyleDeclaration;
