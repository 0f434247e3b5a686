/** Toon (Eq. 13), plain and enhanced. */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { TOON_PARAMETERS } from './parameters.ts';

export const TOON = {
  style: 'toon',
  modes: [
    { id: 'toon', label: 'Toon', key: '2', enhanced: false },
    { id: 'enhanced-toon', label: 'Enhanced toon', key: '3', enhanced: true },
  ],
  chunks: ['toon.glsl'],
  lit: true,
  parameters: TOON_PARAMETERS,
} as const satisfies StyleDeclaration;
