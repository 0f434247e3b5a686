/** Blinn-Phong (Eq. 12), plain and enhanced: the paper's main style and the default mode. */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { BLINN_PHONG_PARAMETERS } from './parameters.ts';

export const BLINN_PHONG = {
  style: 'blinn-phong',
  modes: [
    { id: 'blinn-phong', label: 'Blinn-Phong', key: '0', enhanced: false },
    { id: 'enhanced-blinn-phong', label: 'Enhanced Blinn-Phong', key: '1', enhanced: true },
  ],
  chunks: ['blinnPhong.glsl'],
  lit: true,
  seedScaled: true,
  parameters: BLINN_PHONG_PARAMETERS,
} as const satisfies StyleDeclaration;
