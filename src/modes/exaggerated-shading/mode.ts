/** Exaggerated shading (Rusinkiewicz et al. 2006): per-vertex normals at several scales instead of a screen-space buffer. */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { EXAGGERATED_SHADING_PARAMETERS } from './parameters.ts';

export const EXAGGERATED_SHADING = {
  style: 'exaggerated-shading',
  modes: [{ id: 'exaggerated-shading', label: 'Exaggerated shading (Rusinkiewicz 2006)', key: 'x', enhanced: false }],
  chunks: ['blinnPhong.glsl', 'exaggeratedShading.glsl'],
  lit: true,
  peer: true,
  scaleNormals: true,
  parameters: EXAGGERATED_SHADING_PARAMETERS,
} as const satisfies StyleDeclaration;
