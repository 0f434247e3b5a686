/**
 * The mask view, for teaching: the unsharp mask n − n_s of Eq. 6 on its own, the
 * high-frequency part that sharpening adds (chunks/unsharpMask.glsl), grey where n_s follows
 * n. It has no plain form: compared with its plain counterpart, it stands beside the normals.
 */
import type { StyleDeclaration } from '../modeDeclaration.ts';

export const MASK_VIEW = {
  style: 'mask-view',
  modes: [{ id: 'mask', label: 'Unsharp mask n − n_s', key: 'm', enhanced: true, plain: 'normal' }],
  // a diagnostic view: the light does not act on it, so neither does G
  chunks: ['unsharpMask.glsl'],
  lit: false,
  readsNormals: true,
  parameters: {},
} as const satisfies StyleDeclaration;
