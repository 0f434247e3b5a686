/**
 * The display modes, as the style folders declare them (src/modes/index.ts): the paper's
 * eleven in the seed's order, then the peer methods users compare it with
 * (docs/methods-compared.md). The ids are a public contract: URLs, tests and embedders use them.
 */
import { STYLES } from '../modes/index.ts';
import type { StyleDeclaration } from '../modes/modeDeclaration.ts';

type Declared = (typeof STYLES)[number];
export type ModeId = Declared['modes'][number]['id'];
export type ShadingStyle = Declared['style'];

export { MAX_EXAGGERATED_SCALES } from '../modes/exaggerated-shading/parameters.ts';

export interface ModeInfo {
  id: ModeId;
  label: string;
  /** Keyboard key that selects it: 0-9 follow the seed's subroutine numbers; Lambert, its 11th, is L. */
  key: string;
  style: ShadingStyle;
  /** Uses the sharpened normal n' and, for shading styles, reflectance scaling G. */
  enhanced: boolean;
}

export const MODES: readonly ModeInfo[] = STYLES.flatMap(({ style, modes }) =>
  modes.map(({ id, label, key, enhanced }): ModeInfo => ({ id, label, key, style, enhanced })),
);
export const MODE_IDS: readonly ModeId[] = MODES.map((mode) => mode.id);

const STYLE_OF: ReadonlyMap<string, StyleDeclaration> = new Map(STYLES.map((style) => [style.style, style]));

export function modeInfo(id: ModeId): ModeInfo {
  const info = MODES.find((m) => m.id === id);
  if (!info) throw new Error(`unknown mode "${id}"`);
  return info;
}

/** The declaration of a mode's style (src/modes/<style>/mode.ts). */
export function styleOf(id: ModeId): StyleDeclaration {
  return STYLE_OF.get(modeInfo(id).style)!;
}

/** The plain style of an enhanced mode (enhanced-gooch -> gooch; the mask: its declared plain, the normals); a plain mode is its own. */
export function plainCounterpart(id: ModeId): ModeId {
  const info = modeInfo(id);
  if (!info.enhanced) return id;
  const declared = styleOf(id).modes.find((mode) => mode.id === id)?.plain as ModeId | undefined;
  return declared ?? MODES.find((m) => m.style === info.style && !m.enhanced)?.id ?? id;
}

/** Whether G scales this mode's shading: an enhanced shading style within the chosen scope. */
export function scalesReflectance(id: ModeId, scope: 'all-styles' | 'blinn-phong-only'): boolean {
  return modeNeeds(id).reflectanceScaling && (scope === 'all-styles' || styleOf(id).seedScaled === true);
}

/** What a mode's shader needs: drives the #defines and which data exist. */
export function modeNeeds(id: ModeId): {
  smoothedNormal: boolean;
  curvature: boolean;
  reflectanceScaling: boolean;
  /** A screen-space pre-pass of the view normal and depth (the peer methods). */
  normalBuffer: boolean;
} {
  const { enhanced } = modeInfo(id);
  const style = styleOf(id);
  return {
    smoothedNormal: enhanced,
    curvature: style.showsCurvature === true || (enhanced && style.lit),
    reflectanceScaling: enhanced && style.lit,
    normalBuffer: style.normalBuffer !== undefined,
  };
}

/** A method from another paper or tool, not the paper's (no n', no G). */
export function isPeerMethod(id: ModeId): boolean {
  return styleOf(id).peer === true;
}
