/**
 * The screen-space cavity (Blender's Workbench): its formula as the equations panel shows it, the shader's
 * (shaders/chunks/), in the README's notation (ui/equationNotation.ts hands it in).
 */
import type { Settings } from '../../settings/Settings.ts';
import type { EquationLine, Notation } from '../styleTexts.ts';

export function screenSpaceCavityEquations(
  settings: Settings,
  { v, sub, sup, MINUS, rhoD, rhoS }: Notation,
): { lines: EquationLine[]; notes: string[] } {
  const rho = (name: string): EquationLine => ['\u03C1', sub(name)];
  const lines: EquationLine[] = [];
  const notes: string[] = [];
  lines.push(
    ['d = (n.y(y+s) ', MINUS, ' n.y(y', MINUS, 's)) + (n.x(x+s) ', MINUS, ' n.x(x', MINUS, 's)), s = 1 px × pixel ratio'],
    [
      `c = 2·clamp`,
      sub('soft'),
      `(d, 0.5/${v('cavityRidge')}`,
      sup('2'),
      `) for d > 0, ${MINUS}2·clamp`,
      sub('soft'),
      `(${MINUS}d, 0.7/${v('cavityValley')}`,
      sup('2'),
      ') for d < 0',
    ],
    ['clamp', sub('soft'), '(d, k) = d(1 ', MINUS, ' d·k) below d = 0.5/k, then 0.25/k'],
    rhoD,
    rhoS,
    [
      'I = (',
      v('ka'),
      '·L',
      sub('a'),
      ' + ',
      v('kd'),
      '·',
      ...rho('d'),
      '·L',
      sub('d'),
      ' + ',
      v('ks'),
      '·',
      ...rho('s'),
      '·L',
      sub('s'),
      ')·(c + 1)',
    ],
  );
  notes.push("Blender's Workbench viewport curvature (and Babylon's ScreenSpaceCurvature); 0 where a tap leaves the model.");
  return { lines, notes };
}
