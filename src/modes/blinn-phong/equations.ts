/**
 * Blinn-Phong's formula as the equations panel shows it (paper Eq. 12, chunks/blinnPhong.glsl),
 * in the README's notation (ui/equationNotation.ts hands it in), and its specular term rho_s,
 * which the notation hands to the other styles that read shininess.
 */
import type { Settings } from '../../settings/Settings.ts';
import type { EquationLine, Notation, StyleEquations } from '../styleTexts.ts';

/** rho_s = (n.h)^shininess. */
export function specularLine(n: string, { v, sub, sup }: Pick<Notation, 'v' | 'sub' | 'sup'>): EquationLine {
  return ['\u03C1', sub('s'), ` = (${n}\u00B7h)`, sup(v('shininess')), `, h = normalize(l + v), 0 where ${n}\u00B7l \u2264 0`];
}

export function blinnPhongEquations(_settings: Settings, { v, sub, rhoD, rhoS, G, scaling }: Notation): StyleEquations {
  const rho = (name: string): EquationLine => ['\u03C1', sub(name)];
  const lines: EquationLine[] = [rhoD, rhoS, ...scaling];
  lines.push([
    'I = ',
    v('ka'),
    '\u00B7',
    ...G(['1']),
    '\u00B7L',
    sub('a'),
    ' + ',
    v('kd'),
    '\u00B7',
    ...G(rho('d')),
    '\u00B7L',
    sub('d'),
    ' + ',
    v('ks'),
    '\u00B7',
    ...G(rho('s')),
    '\u00B7L',
    sub('s'),
  ]);
  return { reference: 'Eq. 12', lines, notes: [] };
}
