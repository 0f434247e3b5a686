/** Gooch (Eq. 14), plain and enhanced; its highlight is Blinn-Phong's. */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { GOOCH_PARAMETERS } from './parameters.ts';

export const GOOCH = {
  style: 'gooch',
  modes: [
    { id: 'gooch', label: 'Gooch', key: '4', enhanced: false },
    { id: 'enhanced-gooch', label: 'Enhanced Gooch', key: '5', enhanced: true },
  ],
  chunks: ['gooch.glsl'],
  lit: true,
  parameters: GOOCH_PARAMETERS,
} as const satisfies StyleDeclaration;
