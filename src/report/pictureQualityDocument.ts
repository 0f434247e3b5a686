/**
 * The picture-quality sweep as report sections: HTML (tables, and per analytic surface a
 * plot of picture error against frame time with the Pareto front), Markdown (the table
 * docs/picture-quality.md carries) and CSV. Text from outside is escaped.
 */
import { CURVATURE_METHODS } from '../settings/Settings.ts';
import { paretoFrontOf } from './pictureQuality.ts';
import type { MethodRow, PictureEstimator, PictureQualityResult, PictureQualityRow } from './pictureQualitySweep.ts';

const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];
const colorOf = (estimator: PictureEstimator) => (estimator === 'analytic' ? '#000' : PALETTE[CURVATURE_METHODS.indexOf(estimator) % PALETTE.length]);

function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]!);
}

const fixed = (value: number, digits = 2) => (Number.isFinite(value) ? value.toFixed(digits) : value === Infinity ? '∞' : 'n/a');
const ms = (value: number) => (Number.isFinite(value) ? value.toPrecision(3) : '');
const errorText = (row: PictureQualityRow) => (row.pictureError ? row.pictureError.mean.toPrecision(3) : '');

/** Roughness over the reference estimator's on the same model, or NaN without one. */
function roughnessRatio(result: PictureQualityResult, row: PictureQualityRow): number {
  const reference = result.referenceEstimator && result.rows.find((r) => r.model === row.model && r.estimator === result.referenceEstimator);
  return reference ? row.roughness / reference.roughness : NaN;
}

const HEADERS = ['model', 'triangles', 'estimator', 'quad blockiness', 'facet contrast', 'roughness', 'roughness / reference', 'picture error (mean |ΔL|)', 'frame ms'];

const METHOD_HEADERS = ['model', 'triangles', 'method', 'quad blockiness of L', 'facet contrast of L', 'roughness of L', 'frame ms', 'frame / Blinn-Phong'];

function methodCells(result: PictureQualityResult, row: MethodRow): string[] {
  const plain = result.methodRows.find((r) => r.model === row.model && r.mode === 'blinn-phong');
  const ratio = plain ? row.frameMilliseconds / plain.frameMilliseconds : NaN;
  return [row.model, String(row.triangles), row.mode, fixed(row.blockiness), fixed(row.facetContrast), fixed(row.roughness), ms(row.frameMilliseconds), fixed(ratio)];
}

const METHODS_NOTE =
  'The same metrics on the luminance L of each method in its default settings (the peers have no curvature image of the paper\'s kind); 1 means no quad or triangle structure.';

function rowCells(result: PictureQualityResult, row: PictureQualityRow): string[] {
  const label = row.estimator === result.defaultEstimator ? `${row.estimator} (default)` : row.estimator === 'analytic' ? 'analytic (closed form)' : row.estimator;
  return [row.model, String(row.triangles), label, fixed(row.blockiness), fixed(row.facetContrast), fixed(row.roughness), fixed(roughnessRatio(result, row)), errorText(row), ms(row.frameMilliseconds)];
}

function crawlCells(result: PictureQualityResult): string[][] {
  return result.crawl.map((c) => {
    const plain = result.crawl.find((p) => p.model === c.model && p.mode === 'blinn-phong');
    const ratio = plain && c !== plain ? c.crawl.index / plain.crawl.index : NaN;
    const raw = plain && c !== plain ? c.crawl.temporal / plain.crawl.temporal : NaN;
    return [c.model, c.mode, c.mode === 'blinn-phong' ? '' : c.estimator, c.crawl.temporal.toPrecision(3), c.crawl.spatial.toPrecision(3), fixed(c.crawl.index, 3), fixed(ratio), fixed(raw)];
  });
}
const CRAWL_HEADERS = ['model', 'mode', 'estimator', 'mean |L(t+1) − L(t)|', 'mean |L(x+1) − L(x)|', 'crawl index', 'index / plain', 'raw ratio / plain'];

function plot(rows: PictureQualityRow[]): string {
  const points = rows.filter((r) => r.pictureError && Number.isFinite(r.frameMilliseconds) && r.pictureError.mean > 0);
  if (points.length === 0) return '';
  const [width, height] = [520, 320];
  const margin = { left: 64, right: 130, top: 16, bottom: 44 };
  const xs = points.map((r) => r.frameMilliseconds);
  const ys = points.map((r) => r.pictureError!.mean);
  const range = (values: number[]) => {
    const lo = Math.floor(Math.log10(Math.min(...values)));
    const hi = Math.ceil(Math.log10(Math.max(...values)));
    return [lo, hi === lo ? lo + 1 : hi];
  };
  const [x0, x1] = range(xs);
  const [y0, y1] = range(ys);
  const px = (x: number) => margin.left + ((Math.log10(x) - x0) / (x1 - x0)) * (width - margin.left - margin.right);
  const py = (y: number) => height - margin.bottom - ((Math.log10(y) - y0) / (y1 - y0)) * (height - margin.top - margin.bottom);
  const parts = [`<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-size="11" font-family="sans-serif">`];
  for (let e = x0; e <= x1; e++) parts.push(`<line x1="${px(10 ** e)}" x2="${px(10 ** e)}" y1="${margin.top}" y2="${height - margin.bottom}" stroke="#ddd"/><text x="${px(10 ** e)}" y="${height - margin.bottom + 14}" text-anchor="middle">${ms(10 ** e)}</text>`);
  for (let e = y0; e <= y1; e++) parts.push(`<line x1="${margin.left}" x2="${width - margin.right}" y1="${py(10 ** e)}" y2="${py(10 ** e)}" stroke="#ddd"/><text x="${margin.left - 6}" y="${py(10 ** e) + 4}" text-anchor="end">${(10 ** e).toPrecision(1)}</text>`);
  parts.push(`<text x="${(margin.left + width - margin.right) / 2}" y="${height - 8}" text-anchor="middle">frame time, ms (enhanced Blinn-Phong)</text>`);
  parts.push(`<text transform="translate(14 ${(margin.top + height - margin.bottom) / 2}) rotate(-90)" text-anchor="middle">picture error, mean |ΔL|</text>`);
  const front = paretoFrontOf(points, (r) => r.frameMilliseconds, (r) => r.pictureError!.mean);
  parts.push(`<path d="${front.map((r, i) => `${i ? 'L' : 'M'}${px(r.frameMilliseconds).toFixed(1)},${py(r.pictureError!.mean).toFixed(1)}`).join(' ')}" fill="none" stroke="#333" stroke-dasharray="4 3"/>`);
  const sizes = [...new Set(points.map((r) => r.triangles))].sort((a, b) => a - b);
  for (const row of points) {
    const r = 3 + sizes.indexOf(row.triangles);
    parts.push(`<circle cx="${px(row.frameMilliseconds).toFixed(1)}" cy="${py(row.pictureError!.mean).toFixed(1)}" r="${r}" fill="${colorOf(row.estimator)}" fill-opacity="0.75" stroke="${front.includes(row) ? '#000' : 'none'}" stroke-width="1.5"><title>${escapeHtml(`${row.model}, ${row.estimator}: ${ms(row.frameMilliseconds)} ms, error ${errorText(row)}`)}</title></circle>`);
  }
  let ly = margin.top + 6;
  for (const estimator of [...new Set(points.map((r) => r.estimator))]) {
    parts.push(`<circle cx="${width - 120}" cy="${ly}" r="4" fill="${colorOf(estimator)}"/><text x="${width - 110}" y="${ly + 4}">${escapeHtml(estimator)}</text>`);
    ly += 15;
  }
  parts.push(`<path d="M${width - 124},${ly} h8" stroke="#333" stroke-dasharray="4 3"/><text x="${width - 110}" y="${ly + 4}">Pareto front</text>`);
  parts.push(`<text x="${width - 124}" y="${ly + 20}">larger dot: ${sizes.map((s) => `${s}`).join(' < ')} tris</text>`);
  parts.push('</svg>');
  return parts.join('');
}

const table = (headers: string[], rows: string[][]) =>
  `<table><thead><tr>${headers.map((h) => `<th>${escapeHtml(h)}</th>`).join('')}</tr></thead><tbody>${rows.map((r) => `<tr>${r.map((c) => `<td>${escapeHtml(c)}</td>`).join('')}</tr>`).join('')}</tbody></table>`;

const targetRows = (result: PictureQualityResult) => result.targets.map((t) => [t.name, fixed(t.measured, 3), fixed(t.limit), t.pass === null ? (t.note ?? 'n/a') : t.pass ? 'pass' : 'FAIL']);

export function pictureQualityHtml(result: PictureQualityResult): string {
  const c = result.config;
  const surfaces = [...new Set(result.rows.filter((r) => r.source === 'analytic').map((r) => r.model.split(' ')[0]))];
  const notes = [...result.skipped.map((s) => `skipped ${s}`), ...result.unchecked.map((u) => `not checked: ${u}`)];
  return `<h1>Picture quality</h1>
<p>Sweep "${escapeHtml(c.name)}", ${c.width}x${c.height}, enhanced Blinn-Phong, default settings and camera, ${result.seconds.toFixed(0)} s. Default estimator: ${escapeHtml(result.defaultEstimator)}; roughness reference: ${escapeHtml(result.referenceEstimator ?? 'none in this build')}. Picture error: mean |L − L<sub>analytic</sub>| of the Rec. 709 luminance with lambdaSharp = 0. Frame time: median of ${c.timingFrames}. Crawl: ${c.crawlFrames} frames, ${c.crawlStepDegrees}° orbit steps.</p>
${notes.length ? `<ul>${notes.map((n) => `<li>${escapeHtml(n)}</li>`).join('')}</ul>` : ''}
<h2>Picture-quality targets (issue 11, points 2 and 5)</h2>${table(['target', 'measured', 'limit', ''], targetRows(result))}
<h2>Crawl while orbiting</h2>${table(CRAWL_HEADERS, crawlCells(result))}
<h2>Every estimator on every model</h2>${table(HEADERS, result.rows.map((r) => rowCells(result, r)))}
<h2>Shape-depiction methods compared (issue 13)</h2><p>${escapeHtml(METHODS_NOTE)}</p>${table(METHOD_HEADERS, result.methodRows.map((r) => methodCells(result, r)))}
${surfaces.map((s) => `<section><h2>${escapeHtml(s)}: picture error against frame time</h2>${plot(result.rows.filter((r) => r.model.split(' ')[0] === s))}</section>`).join('\n')}`;
}

export function pictureQualityMarkdown(result: PictureQualityResult): string {
  const c = result.config;
  const md = (headers: string[], rows: string[][]) => [`| ${headers.join(' | ')} |`, `|${headers.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)];
  return [
    `Sweep "${c.name}": ${c.width}x${c.height}, enhanced Blinn-Phong, default settings and camera, default estimator ${result.defaultEstimator}, roughness reference ${result.referenceEstimator ?? 'none in this build'}; ${result.seconds.toFixed(0)} s.`,
    ...result.skipped.map((s) => `- skipped ${s}`),
    ...result.unchecked.map((u) => `- not checked: ${u}`),
    '',
    ...md(['target', 'measured', 'limit', ''], targetRows(result)),
    '',
    ...md(CRAWL_HEADERS, crawlCells(result)),
    '',
    ...md(HEADERS, result.rows.map((r) => rowCells(result, r))),
    '',
    METHODS_NOTE,
    '',
    ...md(METHOD_HEADERS, result.methodRows.map((r) => methodCells(result, r))),
  ].join('\n') + '\n';
}

export function pictureQualityCsv(result: PictureQualityResult): string {
  const header = ['model', 'source', 'triangles', 'estimator', 'blockiness', 'facet_contrast', 'roughness', 'roughness_over_reference', 'picture_error_mean', 'picture_error_p95', 'frame_ms', 'timing'];
  const lines = result.rows.map((r) => [r.model, r.source, r.triangles, r.estimator, r.blockiness, r.facetContrast, r.roughness, roughnessRatio(result, r), r.pictureError?.mean ?? '', r.pictureError?.p95 ?? '', r.frameMilliseconds, r.timing ?? ''].join(','));
  return [header.join(','), ...lines].join('\n') + '\n';
}
