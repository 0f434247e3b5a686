/**
 * The panel's part of a parameter's declaration: its tooltip (also its docs text) and when
 * it acts on the picture, so that the panel shows only what acts. A parameter of a style
 * folder acts where that style is shown (its own, or one that `uses` it) and, with `actsOn`,
 * only where that also holds; a shared one acts where `actsOn` holds. `shownWhen` decides
 * from the whole scene instead (the model, the comparison). Kept beside the range
 * declarations, not in them, so that the viewer's first download carries no texts (issue 14).
 */
import type { ParameterKey, Settings } from './Settings.ts';
import type { ModeInfo } from './modes.ts';
import type { StyleDeclaration } from '../modes/modeDeclaration.ts';

/** shown: acts now. disabled: would act, but another setting overrides it. hidden: does not act. */
export type Applicability = 'shown' | 'disabled' | 'hidden';

export interface PanelContext {
  /** The side of a comparison the panel's shading parameters edit. */
  editedSide: 'left' | 'right';
  /** A file or URL model is shown instead of the built-in one. */
  loadedFile: boolean;
}

/** One side's picture, as the conditions read it. */
export interface SideView {
  settings: Settings;
  mode: ModeInfo;
  style: StyleDeclaration;
  /** Uses the smoothed normal n_s (sharpens). */
  sharpens: boolean;
  /** Could scale its terms by G (an enhanced lit style), whatever the scope. */
  reflectanceScaling: boolean;
  /** G scales it now (within the chosen scope). */
  scaled: boolean;
  /** Measures curvature: shows it, or maps it into G. */
  curvature: boolean;
}

export interface PanelFacts {
  /** The tooltip, in the method's terms; also the docs tables' text. */
  help: string;
  actsOn?: (side: SideView) => boolean | Applicability;
  shownWhen?: (settings: Settings, context: PanelContext) => boolean;
}

export type PanelDeclarations<Declarations> = { readonly [K in keyof Declarations]: PanelFacts };
export type AllPanelDeclarations = { readonly [K in ParameterKey]: PanelFacts };
