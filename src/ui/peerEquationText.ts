/**
 * The peer methods' formulas, as the equations panel shows them: radiance scaling (Vergne et
 * al. 2010), screen-space cavity (Blender's Workbench) and exaggerated shading (Rusinkiewicz,
 * Burns & DeCarlo 2006). The formulas are their shaders' (shaders/chunks/), in the README's
 * notation; equationText.ts puts them together with the paper's.
 */
import type { ParameterKey, Settings } from '../settings/Settings.ts';
import type { ShadingStyle } from '../settings/modes.ts';
import { MINUS, formatValue, sub, sup, type EquationLine } from './equationNotation.ts';

export type PeerStyle = Extract<ShadingStyle, 'radiance-scaling' | 'screen-space-cavity' | 'exaggerated-shading'>;

/** The lines and notes of a peer method; rhoD and rhoS are the lines defining rho_d and rho_s. */
export function peerMethodEquations(
  style: PeerStyle,
  settings: Settings,
  rhoD: EquationLine,
  rhoS: EquationLine,
): { lines: EquationLine[]; notes: string[] } {
  const v = (key: ParameterKey) => formatValue(key, settings[key] as number);
  const rho = (name: string): EquationLine => ['\u03C1', sub(name)];
  const lines: EquationLine[] = [];
  const notes: string[] = [];
  switch (style) {
    case 'radiance-scaling': {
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
        [
          'h',
          sub('xx'),
          ' = g.x(x+1) ',
          MINUS,
          ' g.x(x',
          MINUS,
          '1), h',
          sub('yy'),
          ' likewise; w = silhouette weight of the 8 neighbours',
        ],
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
      break;
    }
    case 'screen-space-cavity':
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
      break;
    case 'exaggerated-shading': {
      const last = String(Math.round(settings.exaggeratedScales) - 1);
      lines.push(
        [
          'n',
          sub('i'),
          ' = n smoothed at σ',
          sub('i'),
          ' = 2',
          sup('i'),
          `·${v('exaggeratedSigma0')} % of the model radius, i = 0…${last}`,
        ],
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
      break;
    }
  }
  return { lines, notes };
}
