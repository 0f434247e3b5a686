/**
 * The display modes: the paper's eleven in the seed's order, then the peer methods users
 * compare it with (docs/methods-compared.md). The ids are a public contract: URLs, tests
 * and embedders use them.
 */

export const MODE_IDS = [
  'lambert',
  'blinn-phong',
  'enhanced-blinn-phong',
  'toon',
  'enhanced-toon',
  'gooch',
  'enhanced-gooch',
  'normal',
  'enhanced-normal',
  'curvature',
  'enhanced-curvature',
  'mask',
  'radiance-scaling',
  'screen-space-cavity',
  'exaggerated-shading',
] as const;

export type ModeId = (typeof MODE_IDS)[number];

export type ShadingStyle =
  | 'lambert'
  | 'blinn-phong'
  | 'toon'
  | 'gooch'
  | 'normal-view'
  | 'curvature-view'
  | 'mask-view'
  | 'radiance-scaling'
  | 'screen-space-cavity'
  | 'exaggerated-shading';

export interface ModeInfo {
  id: ModeId;
  label: string;
  /** Keyboard key that selects it: 0-9 follow the seed's subroutine numbers; Lambert, its 11th, is L. */
  key: string;
  style: ShadingStyle;
  /** Uses the sharpened normal n' and, for shading styles, reflectance scaling G. */
  enhanced: boolean;
}

export const MODES: readonly ModeInfo[] = [
  { id: 'lambert', label: 'Lambert', key: 'l', style: 'lambert', enhanced: false },
  { id: 'blinn-phong', label: 'Blinn-Phong', key: '0', style: 'blinn-phong', enhanced: false },
  { id: 'enhanced-blinn-phong', label: 'Enhanced Blinn-Phong', key: '1', style: 'blinn-phong', enhanced: true },
  { id: 'toon', label: 'Toon', key: '2', style: 'toon', enhanced: false },
  { id: 'enhanced-toon', label: 'Enhanced toon', key: '3', style: 'toon', enhanced: true },
  { id: 'gooch', label: 'Gooch', key: '4', style: 'gooch', enhanced: false },
  { id: 'enhanced-gooch', label: 'Enhanced Gooch', key: '5', style: 'gooch', enhanced: true },
  { id: 'normal', label: 'Normals', key: '8', style: 'normal-view', enhanced: false },
  { id: 'enhanced-normal', label: 'Enhanced normals', key: '9', style: 'normal-view', enhanced: true },
  { id: 'curvature', label: 'Curvature', key: '6', style: 'curvature-view', enhanced: false },
  { id: 'enhanced-curvature', label: 'Enhanced curvature', key: '7', style: 'curvature-view', enhanced: true },
  // a diagnostic view for teaching: the high-frequency part that sharpening adds (Eq. 6)
  { id: 'mask', label: 'Unsharp mask n − n_s', key: 'm', style: 'mask-view', enhanced: true },
  // Peer methods: they shade n itself; their buffers come from a screen-space pre-pass.
  { id: 'radiance-scaling', label: 'Radiance scaling (Vergne 2010)', key: 'r', style: 'radiance-scaling', enhanced: false },
  { id: 'screen-space-cavity', label: 'Screen-space cavity (Blender)', key: 'c', style: 'screen-space-cavity', enhanced: false },
  // per-vertex normals at several scales instead of a screen-space buffer
  { id: 'exaggerated-shading', label: 'Exaggerated shading (Rusinkiewicz 2006)', key: 'x', style: 'exaggerated-shading', enhanced: false },
];

/**
 * Exaggerated shading reads one normal attribute and one varying per scale. Its pixel-probe
 * variant also reads position, normal, n_s and two vertex curvatures (13 attributes of
 * WebGL2's guaranteed 16 at 8 scales) and passes 5 more varying vectors (13 of 15); more
 * scales are clamped to this.
 */
export const MAX_EXAGGERATED_SCALES = 8;

export function modeInfo(id: ModeId): ModeInfo {
  const info = MODES.find((m) => m.id === id);
  if (!info) throw new Error(`unknown mode "${id}"`);
  return info;
}

/** The plain style of an enhanced mode (enhanced-gooch -> gooch; the mask: the normals); a plain mode is its own. */
export function plainCounterpart(id: ModeId): ModeId {
  if (id === 'mask') return 'normal';
  return id.startsWith('enhanced-') ? (id.slice('enhanced-'.length) as ModeId) : id;
}

/** What a mode's shader needs: drives the #defines and which data exist. */
/** Whether G scales this mode's shading: an enhanced shading style within the chosen scope. */
export function scalesReflectance(id: ModeId, scope: 'all-styles' | 'blinn-phong-only'): boolean {
  return modeNeeds(id).reflectanceScaling && (scope === 'all-styles' || modeInfo(id).style === 'blinn-phong');
}

export function modeNeeds(id: ModeId): {
  smoothedNormal: boolean;
  curvature: boolean;
  reflectanceScaling: boolean;
  /** A screen-space pre-pass of the view normal and depth (the peer methods). */
  normalBuffer: boolean;
} {
  const { style, enhanced } = modeInfo(id);
  const shades = style !== 'normal-view' && style !== 'curvature-view' && style !== 'mask-view';
  return {
    smoothedNormal: enhanced,
    curvature: style === 'curvature-view' || (enhanced && shades),
    reflectanceScaling: enhanced && shades,
    normalBuffer: style === 'radiance-scaling' || style === 'screen-space-cavity',
  };
}

/** A method from another paper or tool, not the paper's (no n', no G). */
export function isPeerMethod(id: ModeId): boolean {
  const { style } = modeInfo(id);
  return style === 'radiance-scaling' || style === 'screen-space-cavity' || style === 'exaggerated-shading';
}
