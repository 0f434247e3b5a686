/**
 * Gooch's formula as the equations panel shows it (paper Eq. 14, chunks/gooch.glsl), in the
 * README's notation (ui/equationNotation.ts hands it in).
 */
import type { Settings } from '../../settings/Settings.ts';
import type { EquationLine, Notation, StyleEquations } from '../styleTexts.ts';

export function goochEquations(settings: Settings, { v, sub, n, rhoS, G, scaling }: Notation): StyleEquations {
  const rho = (name: string): EquationLine => ['\u03C1', sub(name)];
  const lines: EquationLine[] = [['t = (1 + ', n, '\u00B7l) / 2'], rhoS];
  const notes: string[] = [];
  lines.push([
    'k',
    sub('cool'),
    ' = k',
    sub('blue'),
    ` + ${v('goochA')}\u00B7k`,
    sub('d'),
    ', k',
    sub('warm'),
    ' = k',
    sub('yellow'),
    ` + ${v('goochB')}\u00B7k`,
    sub('d'),
  ]);
  lines.push(...scaling);
  // mix(unlit, lit, t): warm on the lit side unless goochWarmOnLit is off
  const [unlit, lit] = settings.goochWarmOnLit ? ['cool', 'warm'] : ['warm', 'cool'];
  lines.push(['I = mix(k', sub(unlit), ', k', sub(lit), ', ', ...G(['t']), ') + ', v('ks'), '\u00B7', ...G(rho('s')), '\u00B7L', sub('s')]);
  if (!settings.goochWarmOnLit) notes.push('warm on lit side is off: cool on the lit side, as Eq. 14 reads literally.');
  return { reference: 'Eq. 14', lines, notes };
}
