/**
 * Toon's formula as the equations panel shows it (paper Eq. 13, chunks/toon.glsl), in the
 * README's notation (ui/equationNotation.ts hands it in).
 */
import type { Settings } from '../../settings/Settings.ts';
import type { EquationLine, Notation, StyleEquations } from '../styleTexts.ts';

// the colour names with Unicode subscript digits (they exist for digits, not for letters)
const [sub1, sub2, sub3, sub4] = ['\u2081', '\u2082', '\u2083', '\u2084'];

export function toonEquations(_settings: Settings, { v, sub, sup, rhoD, rhoS, G, scaling }: Notation): StyleEquations {
  const rho = (name: string): EquationLine => ['\u03C1', sub(name)];
  const delta = (name: string): EquationLine => ['\u03B4', sub(name)];
  const lines: EquationLine[] = [rhoD, rhoS];
  lines.push([
    ...delta('a'),
    ' = 1, ',
    ...delta('d'),
    ` = \u230A0.5 + ${v('toonQ')}\u00B7`,
    ...rho('d'),
    sup(v('toonR')),
    `\u230B / ${v('toonQ')}, `,
    ...delta('s'),
    ' = ',
    ...rho('s'),
  ]);
  lines.push(...scaling);
  lines.push([
    'i = ',
    v('toonAmbientWeight'),
    '\u00B7',
    ...G(delta('a')),
    ' + ',
    v('toonDiffuseWeight'),
    '\u00B7',
    ...G(delta('d')),
    ' + ',
    ...G(delta('s')),
  ]);
  lines.push([
    `colour = c${sub1} if i > ${v('toonBand1')}, c${sub2} if i > ${v('toonBand2')}, c${sub3} if i > ${v('toonBand3')}, else c${sub4}`,
  ]);
  return { reference: 'Eq. 13', lines, notes: [] };
}
