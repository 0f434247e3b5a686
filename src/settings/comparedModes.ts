/**
 * The modes the figures and the reports compare, derived from the style folders' declarations
 * (issue 27), in src/modes/folders.txt's order, so that a new style needs no line here:
 * - the paper's styles as its figures show them: each style of the paper that is lit and has
 *   a plain and an enhanced mode, a pair plain | enhanced (Blinn-Phong, toon, Gooch);
 * - the methods compared: the default mode, plain and enhanced (the paper's Blinn-Phong),
 *   then the peer methods' modes (docs/methods-compared.md).
 */
import { STYLES } from '../modes/index.ts';
import type { StyleDeclaration } from '../modes/modeDeclaration.ts';
import { plainCounterpart, type ModeId } from './modes.ts';
import { DEFAULT_SETTINGS } from './presets.ts';

const styles: readonly StyleDeclaration[] = STYLES;

export const PAPER_STYLE_PAIRS: readonly (readonly [ModeId, ModeId])[] = styles
  .filter((style) => style.lit && style.peer !== true)
  .flatMap((style) => {
    const plain = style.modes.find((mode) => !mode.enhanced);
    const enhanced = style.modes.find((mode) => mode.enhanced);
    return plain && enhanced ? [[plain.id as ModeId, enhanced.id as ModeId] as const] : [];
  });

export const COMPARED_METHODS: readonly ModeId[] = [
  plainCounterpart(DEFAULT_SETTINGS.mode),
  DEFAULT_SETTINGS.mode,
  ...styles.filter((style) => style.peer === true).flatMap((style) => style.modes.map((mode) => mode.id as ModeId)),
];
