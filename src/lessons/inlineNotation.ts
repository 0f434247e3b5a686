/**
 * Inline maths in lesson texts, in the equations' notation (ui/equationNotation.ts):
 * `n_s` and `k^2` (one letter or digit), `x_{ab}` and `e^{-P}` (a braced run). Text only.
 */
import { sub, sup, type EquationLine } from '../ui/equationNotation.ts';

const SCRIPT = /([_^])(?:\{([^{}]{1,20})\}|([\p{L}\p{N}]))/gu;

export function inlineNotation(text: string): EquationLine {
  const line: EquationLine = [];
  let at = 0;
  for (const match of text.matchAll(SCRIPT)) {
    // only after a letter, digit, ' or ): a lone "_" or "^" in prose stays as it is
    if (match.index === 0 || !/[\p{L}\p{N}')]/u.test(text[match.index - 1])) continue;
    if (match.index > at) line.push(text.slice(at, match.index));
    const run = match[2] ?? match[3];
    line.push(match[1] === '_' ? sub(run) : sup(run));
    at = match.index + match[0].length;
  }
  if (at < text.length) line.push(text.slice(at));
  return line;
}
