/**
 * The notation the equation texts are written in: lines of plain text with sub- and
 * superscript runs, and numbers formatted like their sliders. Shared by the paper's
 * formulas (equationText.ts) and, handed in, the style folders' own (src/modes/<style>/texts.ts).
 */
import { SETTINGS_SCHEMA, type ParameterKey } from '../settings/Settings.ts';

import type { Segment, EquationLine } from '../modes/styleTexts.ts';

export type { Segment, EquationLine } from '../modes/styleTexts.ts';

export const sub = (text: string): Segment => ({ sub: text });
export const sup = (text: string): Segment => ({ sup: text });
export const MINUS = '\u2212';

/** A line as plain text: subscripts as _x, superscripts as ^x (tests, aria labels). */
export function lineText(line: EquationLine): string {
  return line.map((s) => (typeof s === 'string' ? s : 'sub' in s ? `_${s.sub}` : `^${s.sup}`)).join('');
}

/** A number with the decimals of its slider step, more only if the value needs them. */
export function formatValue(key: ParameterKey, value: number): string {
  const spec = SETTINGS_SCHEMA[key];
  const step = spec.kind === 'number' ? spec.step : 0.01;
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  let text = value.toFixed(decimals);
  if (Math.abs(Number(text) - value) > 1e-9 * Math.max(1, Math.abs(value))) text = String(Number(value.toPrecision(6)));
  return text.replace('-', MINUS);
}
