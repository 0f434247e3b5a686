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
  /** G(argument, P) where the shader scales this mode's terms, else the argument itself. */
  G: (argument: EquationLine) => EquationLine;
  /** Where it scales: how k is estimated, then P and G (Eq. 8); else no line. */
  scaling: EquationLine[];
  /** How k is estimated (curvatureMethod), of n' in the enhanced modes. */
  curvature: EquationLine[];
}

/** A style's formula for the equations panel. */
export interface StyleEquations {
  /** The paper's equation it is, added to the title: 'Eq. 12'. */
  reference?: string;
  lines: EquationLine[];
  notes: string[];
}

/** What the pixel probe says of a style (ui/probeText.ts), where it is not the paper's lit styles' default. */
export interface StyleProbe {
  /** What delta is in it, where it is not rho_d = n.l. */
  readonly delta?: string;
  /** A peer method's own quantities: the labels of the reading's peerCurvature and peerFactor. */
  readonly peer?: { readonly curvature: string; readonly factor: string };
  /** What "this mode uses" says, where the declaration does not tell it. */
  readonly uses?: string;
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
  /** What the pixel probe says of it. */
  readonly probe?: StyleProbe;
  /** Its formula with the live values, for the equations panel (ui/equationText.ts). */
  readonly equations: (settings: Settings, notation: Notation) => StyleEquations;
}
