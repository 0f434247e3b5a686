/** Radiance scaling (Vergne et al. 2010, as MeshLab ships it), over the screen-space gradient buffer. */
import type { StyleDeclaration } from '../modeDeclaration.ts';
import { RADIANCE_SCALING_PARAMETERS } from './parameters.ts';

export const RADIANCE_SCALING = {
  style: 'radiance-scaling',
  modes: [{ id: 'radiance-scaling', label: 'Radiance scaling (Vergne 2010)', key: 'r', enhanced: false }],
  chunks: ['blinnPhong.glsl', 'radianceScalingVergne.glsl'],
  lit: true,
  peer: true,
  normalBuffer: 'NORMAL_BUFFER_RADIANCE_SCALING',
  parameters: RADIANCE_SCALING_PARAMETERS,
} as const satisfies StyleDeclaration;
