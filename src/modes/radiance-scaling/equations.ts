/**
 * Radiance scaling (Vergne et al. 2010, as MeshLab ships it): its formula as the equations panel shows it, the shader's
 * (shaders/chunks/), in the README's notation (ui/equationNotation.ts hands it in).
 */
import type { Settings } from '../../settings/Settings.ts';
import type { EquationLine, Notation } from '../styleTexts.ts';

export function radianceScalingEquations(
  settings: Settings,
  { v, sub, sup, MINUS, rhoD }: Notation,
): { lines: EquationLine[]; notes: string[] } {
  const rho = (name: string): EquationLine => ['\u03C1', sub(name)];
  const lines: EquationLine[] = [];
  const notes: string[] = [];
  const invert = settings.radianceInvert ? `${MINUS}` : '';
  lines.push(
    [`pass 1: g = ${MINUS}n.xy / max(n.z, 0.01)`, sup('0.4'), ', log depth'],
    [
      `c = ${invert}tanh(15·${v('radianceEnhancement')}·(${MINUS}(h`,
      sub('xx'),
      ' + h',
      sub('yy'),
      ')/2) / 3.116)·max(w ',
      MINUS,
      ' 0.5, 0)',
    ],
    ['h', sub('xx'), ' = g.x(x+1) ', MINUS, ' g.x(x', MINUS, '1), h', sub('yy'), ' likewise; w = silhouette weight of the 8 neighbours'],
    [
      'σ(ρ,c) = (a·e',
      sup(`${MINUS}c`),
      ' + ρ(1 ',
      MINUS,
      ' a ',
      MINUS,
      ' a·e',
      sup(`${MINUS}c`),
      ')) / (a + ρ(e',
      sup(`${MINUS}c`),
      ` ${MINUS} a ${MINUS} a·e`,
      sup(`${MINUS}c`),
      ')), a = 0.1',
    ],
  );
  if (settings.radianceLitSpheres) {
    lines.push(
      [
        `S = mix(S`,
        sub('concave'),
        ', S',
        sub('convex'),
        `, smoothstep(0.3, 0.7, c`,
        sub('t'),
        `/2 + 1/2)), c`,
        sub('t'),
        ` = c with ${v('radianceTransition')} for the enhancement`,
      ],
      ['I = S·σ(|S|, c)'],
    );
    notes.push(
      'Vergne et al. 2010 with two lit spheres, as MeshLab ships it; our spheres are drawn in the shader, lit by the light. c is in pixel units.',
    );
  } else {
    lines.push(rhoD, ['I = ', v('ka'), '·L', sub('a'), ' + ', v('kd'), '·', ...rho('d'), '·σ(', ...rho('d'), ',c)·L', sub('d')]);
    notes.push('Vergne et al. 2010, Lambertian, as MeshLab ships it; c is in pixel units, so features keep their width in pixels.');
  }
  return { lines, notes };
}
