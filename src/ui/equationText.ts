/**
 * The formula of the current mode with the live parameter values, as lines of text with
 * sub- and superscripts. Pure: settings in, lines out (the EquationsPanel draws them, the
 * unit test reads them). The formulas are the shaders' (shaders/chunks/*.glsl), in the
 * README's notation. In a comparison they are of one side: the one the panel edits.
 */
import type { ParameterKey, Settings } from '../settings/Settings.ts';
import { modeInfo, modeNeeds, scalesReflectance } from '../settings/modes.ts';
import { sideSettings, type CompareSide } from '../settings/compareSides.ts';
import { MINUS, formatValue, sub, sup, type EquationLine } from './equationNotation.ts';
import { STYLE_TEXTS } from '../modes/texts.ts';
import type { Notation } from '../modes/styleTexts.ts';
import { specularLine } from '../modes/blinn-phong/equations.ts';

export { formatValue, lineText, type EquationLine, type Segment } from './equationNotation.ts';

export interface Equations {
  title: string;
  lines: EquationLine[];
  /** Short remarks on the settings that change the formula (linked lambdas, where G applies). */
  notes: string[];
}

/** The equations of `side` (the right side, i.e. the settings themselves, unless comparing). */
export function equationsFor(all: Settings, side: CompareSide = 'right'): Equations {
  const comparing = all.compare !== 'off';
  const shown: CompareSide = comparing ? side : 'right';
  const settings = sideSettings(all, shown);
  const info = modeInfo(settings.mode);
  const enhanced = info.enhanced;
  const needs = modeNeeds(settings.mode);
  // the shader applies G only where both the mode and the "G applies to" scope say so (shaderVariant.ts)
  const scaled = scalesReflectance(settings.mode, settings.reflectanceScaling);
  const v = (key: ParameterKey) => formatValue(key, settings[key] as number);
  const n = enhanced ? "n'" : 'n';
  const lines: EquationLine[] = [];
  const notes: string[] = [];

  if (enhanced) lines.push(...sharpeningLines(settings));

  const rhoD: EquationLine = ['\u03C1', sub('d'), ` = max(${n}\u00B7l, 0)`];
  const notation: Notation = {
    v: (key) => v(key as ParameterKey),
    sub,
    sup,
    MINUS,
    n,
    rhoD,
    rhoS: specularLine(n, { v: (key) => v(key as ParameterKey), sub, sup }),
    G: (argument) => (scaled ? ['G(', ...argument, ',P)'] : argument),
    scaling: scaled ? scalingLines(settings) : [],
    curvature: curvatureLines(settings),
  };
  // each style writes its own formula (src/modes/<style>/texts.ts)
  const own = STYLE_TEXTS.find((texts) => texts.style === info.style)!.equations(settings, notation);
  let title: string = own.reference ? `${info.label} (${own.reference})` : info.label;
  lines.push(...own.lines);
  notes.push(...own.notes);

  if (needs.reflectanceScaling && !scaled)
    notes.push(
      `G is not applied: "G applies to" is ${settings.reflectanceScaling}, so only enhanced Blinn-Phong scales; this mode uses n' alone.`,
    );
  if (scaled && settings.linkLambdas) notes.push('one lambda for both: the curvature mapping uses lambda sharpen.');
  if (all.compare === 'difference') {
    lines.push([
      `difference view: colour = diverging(${formatValue('differenceGain', all.differenceGain)}\u00B7(Y`,
      sub('right'),
      ` ${MINUS} Y`,
      sub('left'),
      ')), Y = 0.2126R + 0.7152G + 0.0722B',
    ]);
  }
  if (comparing) {
    title += ` \u2014 ${shown} side`;
    notes.push(`values of the ${shown} side of the comparison ("edit side" in the Compare folder chooses which).`);
  }
  return { title, lines, notes };
}

/** Eq. 5 and 6: the smoothed and the sharpened normal. */
function sharpeningLines(settings: Settings): EquationLine[] {
  const lambda = settings.lambdaSharp;
  const magnitude = formatValue('lambdaSharp', Math.abs(lambda));
  const sign = lambda < 0 ? MINUS : '+';
  return [
    ["n' = normalize(n ", sign, ` ${magnitude} (n ${MINUS} n`, sub('s'), '))'],
    ['n', sub('s'), ` = n smoothed by a Gaussian of \u03C3 = ${formatValue('sigma', settings.sigma)} % of the model radius`],
    ...(settings.detailSigma > 0
      ? [
          [
            'detail floor: the mask is n',
            sub('\u03C30'),
            ` ${MINUS} n`,
            sub('s'),
            `, n`,
            sub('\u03C30'),
            ` = n smoothed at \u03C3`,
            sub('0'),
            ` = ${formatValue('detailSigma', settings.detailSigma)} %`,
          ] satisfies EquationLine,
        ]
      : []),
  ];
}

/** The curvature estimator, then Eq. 8: P and G. */
function scalingLines(settings: Settings): EquationLine[] {
  // with linkLambdas the seed's single lambda serves both uses (validateSettings keeps them equal)
  const lambda = settings.linkLambdas ? formatValue('lambdaSharp', settings.lambdaSharp) : formatValue('lambdaCurv', settings.lambdaCurv);
  return [
    ...curvatureLines(settings),
    [`P = (${lambda}\u00B7|k|)`, sup(formatValue('alpha', settings.alpha))],
    ['G(\u03B4,P) = \u03B4 / (\u03B4 + (1 ', MINUS, ' \u03B4)\u00B7e', sup('P'), ')'],
  ];
}

/** How k is estimated (curvatureMethod), of n' in the enhanced modes. */
function curvatureLines(settings: Settings): EquationLine[] {
  const n = modeInfo(settings.mode).enhanced ? "n'" : 'n';
  switch (settings.curvatureMethod) {
    case 'shape-operator':
      return [
        ['k = H\u00B7L (mean curvature \u00D7 model radius), H = \u00BD tr(G', sup(`${MINUS}1`), 'B)'],
        [
          'G',
          sub('ij'),
          ' = \u2202p',
          sub('i'),
          '\u00B7\u2202p',
          sub('j'),
          ', B',
          sub('ij'),
          ' = \u2202p',
          sub('i'),
          `\u00B7\u2202${n}`,
          sub('j'),
          ' (screen derivatives, shape operator)',
        ],
      ];
    case 'hessian':
      return [
        ['k = H\u00B7L (mean curvature \u00D7 model radius), H = ', MINUS, '\u00BD div g (Sobel 3\u00D73, Hessian)'],
        [`g = ${MINUS}${n}.xy / ${n}.z`, sup(`f`), `, f = ${formatValue('hessianForeshortening', settings.hessianForeshortening)}`],
      ];
    case 'vertex':
      return [
        [
          'k = H\u00B7L (mean curvature \u00D7 model radius), H = \u00BD(\u03BA',
          sub('1'),
          ' + \u03BA',
          sub('2'),
          ') of per-vertex curvature tensors (Rusinkiewicz), interpolated',
        ],
        ...(modeInfo(settings.mode).enhanced
          ? [
              [
                `K(n') = (1 + \u03BB)K(n) ${MINUS} \u03BBK(n`,
                sub('s'),
                `), \u03BB = ${formatValue('lambdaSharp', settings.lambdaSharp)}`,
              ] as EquationLine,
            ]
          : []),
      ];
    case 'vertex-exact':
      return [
        [
          'k = H\u00B7L (mean curvature \u00D7 model radius), H = \u00BD(\u03BA',
          sub('1'),
          ' + \u03BA',
          sub('2'),
          `) of the vertex tensor of ${n}`,
          sub('v'),
          ' (Rusinkiewicz), interpolated',
        ],
        ...(modeInfo(settings.mode).enhanced
          ? [
              [
                `n'`,
                sub('v'),
                ` = normalize(n + \u03BB(n ${MINUS} n`,
                sub('s'),
                ')) per vertex, recomputed for each \u03BB and \u03C3',
              ] as EquationLine,
            ]
          : []),
      ];
    case 'seed':
      return [
        [
          `k = 4\u00B7(cross(${n} ${MINUS} \u2202`,
          sub('x'),
          `${n}, ${n} + \u2202`,
          sub('x'),
          `${n}).y ${MINUS} cross(${n} ${MINUS} \u2202`,
          sub('y'),
          `${n}, ${n} + \u2202`,
          sub('y'),
          `${n}).x) / depth`,
        ],
        ['clamped to [', MINUS, '1, 1] (seed heuristic: depends on resolution and distance)'],
      ];
  }
}
