/** Lambert: the seed's eleventh subroutine, K_a L_a + K_d rho_d L_d (Blinn-Phong without the highlight). */
import type { StyleDeclaration } from '../modeDeclaration.ts';

export const LAMBERT = {
  style: 'lambert',
  // the seed's 11th subroutine: no digit left, so L
  modes: [{ id: 'lambert', label: 'Lambert', key: 'l', enhanced: false }],
  chunks: ['blinnPhong.glsl'],
  lit: true,
  parameters: {},
} as const satisfies StyleDeclaration;
