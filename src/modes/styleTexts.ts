/**
 * The type of a style folder's texts.ts: what the panel, the equations, the canvas's
 * description and the docs read, loaded after the first frame (the declaration, mode.ts, is
 * modeDeclaration.ts's). Apart from it so that the declarations import no settings type back.
 */
import type { PanelDeclarations } from '../settings/parameterPanel.ts';
import type { Settings } from '../settings/Settings.ts';

/** The equations' notation (ui/equationNotation.ts): plain text, or a subscript / superscript run. */
export type Segment = string | { sub: string } | { sup: string };
export type EquationLine = Segment[];

/** What a style's equations are written with: its values as their sliders show them, sub- and superscripts. */
export interface Notation {
  /** A parameter's value with the decimals of its slider. */
  v: (key: keyof Settings) => string;
  sub: (text: string) => Segment;
  sup: (text: string) => Segment;
  MINUS: string;
  /** n or n' (enhanced), and the lines defining rho_d and rho_s with it. */
  n: string;
  rhoD: EquationLine;
  rhoS: EquationLine;
}

/** texts.ts: what the panel and the docs read, loaded after the first frame. */
export interface StyleTexts<Parameters = Record<never, never>> {
  /** The folder's style (mode.ts). */
  readonly style: string;
  /** The paper, tool or equation it comes from. */
  readonly source: string;
  /** Parameters of other folders it reads (Blinn-Phong's weights and colours): the panel shows them in this style too. */
  readonly uses?: readonly string[];
  /** Its parameters' tooltips and when they act. */
  readonly parameters: PanelDeclarations<Parameters>;
  /** What its colours mean, for the canvas's text alternative (ui/viewDescription.ts). */
  readonly colours: (settings: Settings) => string;
  /** Its formula with the live values, for the equations panel (ui/equationText.ts); the paper's styles' are there. */
  readonly equations?: (settings: Settings, notation: Notation) => { lines: EquationLine[]; notes: string[] };
}
