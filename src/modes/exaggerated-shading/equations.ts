/**
 * Exaggerated shading (Rusinkiewicz, Burns & DeCarlo 2006): its formula as the equations panel shows it, the shader's
 * (shaders/chunks/), in the README's notation (ui/equationNotation.ts hands it in).
 */
import type { Settings } from '../../settings/Settings.ts';
import type { EquationLine, Notation } from '../styleTexts.ts';

export function exaggeratedShadingEquations(
  settings: Settings,
  { v, sub, sup, MINUS }: Notation,
): { lines: EquationLine[]; notes: string[] } {
  const lines: EquationLine[] = [];
  const notes: string[] = [];
  const last = String(Math.round(settings.exaggeratedScales) - 1);
  lines.push(
    ['n', sub('i'), ' = n smoothed at σ', sub('i'), ' = 2', sup('i'), `·${v('exaggeratedSigma0')} % of the model radius, i = 0…${last}`],
    ['l', sub('i'), ' = normalize(l ', MINUS, ' (l·n', sub('i+1'), ')n', sub('i+1'), `) for i < ${last}; l`, sub(last), ' = l'],
    [
      'k',
      sub('i'),
      ' = σ',
      sub('i'),
      sup(v('exaggeratedContribution')),
      ' / Σ',
      sub('j'),
      'σ',
      sub('j'),
      sup(v('exaggeratedContribution')),
    ],
    ['c = 0.5 + 0.5·Σ', sub('i'), 'k', sub('i'), `·clamp(${v('exaggeration')}·n`, sub('i'), '·l', sub('i'), `, ${MINUS}1, 1)`],
    ['I = c·L', sub('d')],
  );
  notes.push(
    'Rusinkiewicz, Burns & DeCarlo 2006, per fragment from per-vertex normals at each scale; the light of each scale is grazing to the next-coarser normal.',
  );
  return { lines, notes };
}
