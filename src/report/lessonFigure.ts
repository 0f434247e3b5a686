/**
 * The curvature lesson's figure (scripts/lesson-figure.mjs writes it to public/lessons/):
 * the report's error against frame time, log-log with the Pareto front, for one surface at
 * one resolution, drawn large enough to read on a 375-px phone and from the back of a lecture
 * hall. Each estimator's points are joined in the order of their triangle counts. The figure
 * names its own provenance: date, renderer and the size of the sweep that measured it.
 */
import { ESTIMATOR_COLORS, escapeHtml, paretoFront } from './reportDocument.ts';
import type { SweepResult, SweepRow } from './sweep.ts';

const WIDTH = 600;
const FONT = 22;
const SMALL = 16;
const MARGIN = { left: 110, right: 36, top: 24 };
/** The plot's lower edge: the axis labels, the legend and the provenance notes come below it. */
const PLOT_BOTTOM = 370;
const FLOOR = 1e-7; // an error of 0 (none seen) is drawn at 0.00001 %, the log scale has no 0

const percent = (value: number) => `${+(100 * value).toPrecision(2)} %`;
const milliseconds = (value: number) => `${+value.toPrecision(2)}`;
const thousands = (triangles: number) => `${triangles < 10_000 ? +(triangles / 1000).toFixed(1) : Math.round(triangles / 1000)}k`;

/** The decades [lo, hi] that hold all values, at least one wide. */
function decades(values: number[]): [number, number] {
  const lo = Math.floor(Math.log10(Math.min(...values)));
  const hi = Math.ceil(Math.log10(Math.max(...values)));
  return [lo, hi === lo ? lo + 1 : hi];
}

/** Splits a long text (the renderer string) into lines of at most `width` characters, at spaces or commas. */
function wrap(text: string, width: number): string[] {
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(/(?<=[ ,])/)) {
    if (line && (line + word).trimEnd().length > width) {
      lines.push(line.trimEnd());
      line = '';
    }
    line += word;
  }
  return [...lines, line.trimEnd()].filter((l) => l !== '');
}

/** The rows the figure shows: `surface` at width x height. */
export function figureRows(result: SweepResult, surface: string, width: number, height: number): SweepRow[] {
  return result.rows.filter((row) => row.surface === surface && row.width === width && row.height === height);
}

/** A standalone SVG of `rows` (one surface, one resolution) and where they come from. */
export function lessonFigureSvg(result: SweepResult, rows: SweepRow[], command: string): string {
  if (rows.length === 0) throw new Error('the lesson figure has no rows to draw');
  const time = (row: SweepRow) => Math.max(row.frameMilliseconds, 1e-3);
  const error = (row: SweepRow) => Math.max(row.error.awayFromSilhouette.median, FLOOR);
  const [x0, x1] = decades(rows.map(time));
  const [y0, y1] = decades(rows.map(error));
  const plotBottom = PLOT_BOTTOM;
  const px = (x: number) => MARGIN.left + ((Math.log10(x) - x0) / (x1 - x0)) * (WIDTH - MARGIN.left - MARGIN.right);
  const py = (y: number) => plotBottom - ((Math.log10(y) - y0) / (y1 - y0)) * (plotBottom - MARGIN.top);
  const at = (row: SweepRow) => `${px(time(row)).toFixed(1)},${py(error(row)).toFixed(1)}`;
  const parts: string[] = [];
  for (let e = x0; e <= x1; e++)
    parts.push(
      `<line x1="${px(10 ** e)}" x2="${px(10 ** e)}" y1="${MARGIN.top}" y2="${plotBottom}" stroke="#ccc"/>`,
      `<text x="${px(10 ** e)}" y="${plotBottom + FONT + 4}" text-anchor="middle">${milliseconds(10 ** e)}</text>`,
    );
  for (let e = y0; e <= y1; e++)
    parts.push(
      `<line x1="${MARGIN.left}" x2="${WIDTH - MARGIN.right}" y1="${py(10 ** e)}" y2="${py(10 ** e)}" stroke="#ccc"/>`,
      `<text x="${MARGIN.left - 8}" y="${py(10 ** e) + FONT / 3}" text-anchor="end">${percent(10 ** e)}</text>`,
    );
  const timing = rows[0].timing === 'gpu-timer-query' ? 'GPU timer' : 'wall clock';
  parts.push(
    `<text x="${(MARGIN.left + WIDTH - MARGIN.right) / 2}" y="${plotBottom + 2 * FONT + 12}" text-anchor="middle">frame time, ms (${timing})</text>`,
    `<text transform="translate(${FONT} ${(MARGIN.top + plotBottom) / 2}) rotate(-90)" text-anchor="middle">median error</text>`,
  );
  const front = paretoFront(rows);
  parts.push(`<path d="M${front.map(at).join(' L')}" fill="none" stroke="#111" stroke-width="2" stroke-dasharray="6 4"/>`);
  const estimators = [...new Set(rows.map((row) => row.estimator))];
  for (const estimator of estimators) {
    const own = rows.filter((row) => row.estimator === estimator).sort((a, b) => a.triangles - b.triangles);
    const color = ESTIMATOR_COLORS[estimator];
    parts.push(`<path d="M${own.map(at).join(' L')}" fill="none" stroke="${color}" stroke-width="2.5"/>`);
    for (const [i, row] of own.entries()) {
      const [x, y] = at(row).split(',');
      const label = `${estimator}, ${thousands(row.triangles)} triangles: ${milliseconds(row.frameMilliseconds)} ms, ${percent(row.error.awayFromSilhouette.median)}`;
      parts.push(
        `<circle cx="${x}" cy="${y}" r="${5 + 2.5 * i}" fill="${color}" stroke="${front.includes(row) ? '#111' : '#fff'}" stroke-width="2"><title>${escapeHtml(label)}</title></circle>`,
      );
    }
  }
  // the legend below the plot, three to a row, then the Pareto front and the marker sizes
  let y = plotBottom + 3 * FONT + 26;
  for (const [i, estimator] of estimators.entries()) {
    const x = 26 + (i % 3) * 195;
    if (i > 0 && i % 3 === 0) y += FONT + 8;
    parts.push(
      `<circle cx="${x + 8}" cy="${y - FONT / 3}" r="8" fill="${ESTIMATOR_COLORS[estimator]}"/>`,
      `<text x="${x + 22}" y="${y}">${escapeHtml(estimator)}</text>`,
    );
  }
  const sizes = [...new Set(rows.map((row) => row.triangles))].sort((a, b) => a - b).map(thousands);
  const x = 26 + (estimators.length % 3) * 195;
  if (estimators.length % 3 === 0) y += FONT + 8;
  parts.push(`<path d="M${x},${y - FONT / 3} h26" stroke="#111" stroke-width="2" stroke-dasharray="6 4"/>`);
  parts.push(`<text x="${x + 32}" y="${y}">Pareto front</text>`);
  const { config } = result;
  const sweep = `${config.surfaces.length} surface${config.surfaces.length === 1 ? '' : 's'} (${config.surfaces.join(', ')}) × ${config.tessellations.map(thousands).join(', ')} triangles × ${config.resolutions.map(([w, h]) => `${w}x${h}`).join(', ')} × ${config.estimators.length} estimators, ${config.frames} frames each`;
  const notes = [
    ...wrap(`${rows[0].surface} at ${rows[0].width}x${rows[0].height}, error away from the outline; dots grow with the triangles (${sizes.join(', ')})`, 74),
    `measured ${result.date.slice(0, 10)} by ${command} in ${Math.round(result.seconds)} s:`,
    ...wrap(sweep, 74),
    ...wrap(`renderer: ${result.renderer}`, 74),
  ];
  for (const [i, note] of notes.entries())
    parts.push(`<text x="8" y="${y + FONT + 8 + i * (SMALL + 4)}" font-size="${SMALL}" fill="#333">${escapeHtml(note)}</text>`);
  const height = Math.ceil(y + FONT + 8 + notes.length * (SMALL + 4));
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${WIDTH}" height="${height}" viewBox="0 0 ${WIDTH} ${height}" font-family="sans-serif" font-size="${FONT}" fill="#111">`,
    `<title>Curvature estimators on the ${escapeHtml(rows[0].surface)}: error against frame time</title>`,
    `<rect width="${WIDTH}" height="${height}" fill="#fff"/>`,
    ...parts,
    '</svg>',
  ].join('\n') + '\n';
}
