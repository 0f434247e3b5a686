/** The normal view: 0.5 n + 0.5 as colour, of n or of the sharpened n'. */
import type { StyleDeclaration } from '../modeDeclaration.ts';

export const NORMAL_VIEW = {
  style: 'normal-view',
  modes: [
    { id: 'normal', label: 'Normals', key: '8', enhanced: false },
    { id: 'enhanced-normal', label: 'Enhanced normals', key: '9', enhanced: true },
  ],
  chunks: ['normalView.glsl'],
  lit: false,
  parameters: {},
} as const satisfies StyleDeclaration;
