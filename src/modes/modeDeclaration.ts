/**
 * How a shading style declares itself in its folder: mode.ts, what the first frame needs
 * (its modes: id, key, name; what its shader needs; its parameters), and texts.ts, what it
 * does not (where it comes from, its parameters' tooltips and when they act, the shared
 * parameters it reads). src/modes/index.ts and src/modes/texts.ts list the folders; the mode
 * list, the keys, the #defines (STYLE_<STYLE>), the #includes of the chunks, the panel and its
 * applicability and the docs tables derive from these (docs/adding-a-mode.md).
 */
import type { ParameterDeclaration } from '../settings/parameterSpec.ts';

export interface ModeEntry {
  /** A public contract: URLs, tests and embedders use it. */
  readonly id: string;
  readonly label: string;
  /** Keyboard key that selects it: 0-9 follow the seed's subroutine numbers. */
  readonly key: string;
  /** Uses the sharpened normal n' (so n_s) and, for lit styles, reflectance scaling G. */
  readonly enhanced: boolean;
  /** An enhanced mode whose style has no plain mode: the mode it is compared with (compareLeftMode auto). */
  readonly plain?: string;
}

export interface StyleDeclaration {
  /** The style's id, also its folder's name; its #define is STYLE_<STYLE> (src/render/styleChunks.ts). */
  readonly style: string;
  readonly modes: readonly ModeEntry[];
  /**
   * Its GLSL, files of shaders/chunks/ in include order: one of them defines its colour,
   * `void shade<Style>(inout SurfaceShading surface, StyleInputs inputs)` (shade + the style
   * id in PascalCase: shadeMyStyle for my-style), which chunks/shadeSurface.glsl calls.
   */
  readonly chunks: readonly string[];
  /** Shaded by the light: its enhanced form scales each term by G, and the light acts on it. */
  readonly lit: boolean;
  /** Shows the curvature itself: needs it without G (the curvature view). */
  readonly showsCurvature?: true;
  /** The seed applied G to this style only (reflectanceScaling 'blinn-phong-only' keeps it). */
  readonly seedScaled?: true;
  /** A method from another paper or tool: shades n itself (no n', no G). */
  readonly peer?: true;
  /** Reads the screen-space pre-pass of the view normal (its #define): its picture depends on the pixel size. */
  readonly normalBuffer?: string;
  /** Reads n and n_s as well as n' (the unsharp mask n − n_s): the stages pass all three (USE_ALL_NORMALS), as for the pixel probe. */
  readonly readsNormals?: true;
  /** Reads per-vertex normals at several scales (exaggeratedScales of them). */
  readonly scaleNormals?: true;
  /** Its own parameters: they act where this style is shown. */
  readonly parameters: { readonly [key: string]: ParameterDeclaration };
}
