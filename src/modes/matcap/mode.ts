/**
 * MatCap (a "lit sphere", Sloan et al. 2001): the colour a sphere painted in view space has
 * where its normal is the surface's. Sculpting tools shade with it to judge shape: it turns
 * with the camera and ignores the scene's light. Ours is painted in the shader (chunks/matcap.glsl).
 */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { MATCAP_PARAMETERS } from './parameters.ts';

export const MATCAP = {
  style: 'matcap',
  modes: [{ id: 'matcap', label: 'MatCap (lit sphere)', key: 'a', enhanced: false }],
  // view-locked: the light does not act on it, so neither does G
  chunks: ['matcap.glsl'],
  lit: false,
  parameters: MATCAP_PARAMETERS,
} as const satisfies StyleDeclaration;
