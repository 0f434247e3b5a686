/** The screen-space cavity of Blender's Workbench: Blinn-Phong scaled by the viewport curvature c + 1. */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { SCREEN_SPACE_CAVITY_PARAMETERS } from './parameters.ts';

export const SCREEN_SPACE_CAVITY = {
  style: 'screen-space-cavity',
  modes: [{ id: 'screen-space-cavity', label: 'Screen-space cavity (Blender)', key: 'c', enhanced: false }],
  chunks: ['blinnPhong.glsl', 'screenSpaceCavity.glsl'],
  lit: true,
  peer: true,
  normalBuffer: 'NORMAL_BUFFER_VIEW_NORMAL',
  parameters: SCREEN_SPACE_CAVITY_PARAMETERS,
} as const satisfies StyleDeclaration;
