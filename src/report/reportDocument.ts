/**
 * The sweep as files: a standalone HTML page (per surface a log-log plot of error against
 * frame time with the Pareto front marked, and a table), a CSV, and a Markdown summary.
 * Every text that comes from outside (the renderer string) is escaped.
 */
import { scaleHtml, scaleMarkdown } from './scaleDocument.ts';
import type { SweepResult, SweepRow } from './sweep.ts';
import type { CurvatureMethod } from '../settings/Settings.ts';
import { pictureQualityHtml, pictureQualityMarkdown } from './pictureQualityDocument.ts';

export const ESTIMATOR_COLORS: Record<CurvatureMethod, string> = {
  'shape-operator': '#1f77b4',
  hessian: '#d62728',
  vertex: '#2ca02c',
  'vertex-exact': '#8c564b',
  seed: '#9467bd',
};

export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]!);
}

const percent = (value: number) => (Number.isFinite(value) ? `${(100 * value).toPrecision(3)} %` : 'n/a');
const ms = (value: number) => (Number.isFinite(value) ? value.toPrecision(3) : 'n/a');

/** Rows no other row beats in both frame time and median error (away from the silhouette). */
export function paretoFront(rows: SweepRow[]): SweepRow[] {
  const sorted = [...rows].sort((a, b) => a.frameMilliseconds - b.frameMilliseconds || a.error.awayFromSilhouette.median - b.error.awayFromSilhouette.median);
  const front: SweepRow[] = [];
  let best = Infinity;
  for (const row of sorted) {
    const error = row.error.awayFromSilhouette.median;
    if (error < best) {
      front.push(row);
      best = error;
    }
  }
  return front;
}

function plot(rows: SweepRow[]): string {
  const width = 520;
  const height = 340;
  const margin = { left: 64, right: 16, top: 16, bottom: 44 };
  const floor = 1e-5;
  const xs = rows.map((r) => Math.max(r.frameMilliseconds, 1e-3));
  const ys = rows.map((r) => Math.max(r.error.awayFromSilhouette.median, floor));
  const logRange = (values: number[]) => {
    const lo = Math.floor(Math.log10(Math.min(...values)));
    const hi = Math.ceil(Math.log10(Math.max(...values)));
    return [lo, hi === lo ? lo + 1 : hi];
  };
  const [x0, x1] = logRange(xs);
  const [y0, y1] = logRange(ys);
  const px = (x: number) => margin.left + ((Math.log10(x) - x0) / (x1 - x0)) * (width - margin.left - margin.right);
  const py = (y: number) => height - margin.bottom - ((Math.log10(y) - y0) / (y1 - y0)) * (height - margin.top - margin.bottom);
  const parts: string[] = [`<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-size="11" font-family="sans-serif">`];
  for (let e = x0; e <= x1; e++) parts.push(`<line x1="${px(10 ** e)}" x2="${px(10 ** e)}" y1="${margin.top}" y2="${height - margin.bottom}" stroke="#ddd"/><text x="${px(10 ** e)}" y="${height - margin.bottom + 14}" text-anchor="middle">${ms(10 ** e)}</text>`);
  for (let e = y0; e <= y1; e++) parts.push(`<line x1="${margin.left}" x2="${width - margin.right}" y1="${py(10 ** e)}" y2="${py(10 ** e)}" stroke="#ddd"/><text x="${margin.left - 6}" y="${py(10 ** e) + 4}" text-anchor="end">${percent(10 ** e)}</text>`);
  parts.push(`<text x="${(margin.left + width - margin.right) / 2}" y="${height - 8}" text-anchor="middle">frame time, ms (median of ${rows[0]?.timing === 'gpu-timer-query' ? 'GPU timer queries' : 'readPixels-synchronised wall clock'})</text>`);
  parts.push(`<text transform="translate(14 ${(margin.top + height - margin.bottom) / 2}) rotate(-90)" text-anchor="middle">median relative error, away from silhouette</text>`);
  const front = paretoFront(rows);
  const frontPath = front.map((r, i) => `${i ? 'L' : 'M'}${px(Math.max(r.frameMilliseconds, 1e-3)).toFixed(1)},${py(Math.max(r.error.awayFromSilhouette.median, floor)).toFixed(1)}`).join(' ');
  parts.push(`<path d="${frontPath}" fill="none" stroke="#333" stroke-dasharray="4 3"/>`);
  for (const row of rows) {
    const x = px(Math.max(row.frameMilliseconds, 1e-3));
    const y = py(Math.max(row.error.awayFromSilhouette.median, floor));
    const onFront = front.includes(row);
    const size = 3 + Math.log2(row.width / 200);
    parts.push(`<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="${size.toFixed(1)}" fill="${ESTIMATOR_COLORS[row.estimator]}" fill-opacity="0.75" stroke="${onFront ? '#000' : 'none'}" stroke-width="1.5"><title>${escapeHtml(`${row.estimator}, ${row.triangles} triangles, ${row.width}x${row.height}: ${ms(row.frameMilliseconds)} ms, ${percent(row.error.awayFromSilhouette.median)}`)}</title></circle>`);
  }
  let ly = margin.top + 6;
  for (const [estimator, color] of Object.entries(ESTIMATOR_COLORS)) {
    parts.push(`<circle cx="${width - 120}" cy="${ly}" r="4" fill="${color}"/><text x="${width - 110}" y="${ly + 4}">${estimator}</text>`);
    ly += 15;
  }
  parts.push(`<path d="M${width - 124},${ly} h8" stroke="#333" stroke-dasharray="4 3"/><text x="${width - 110}" y="${ly + 4}">Pareto front</text>`);
  parts.push('</svg>');
  return parts.join('');
}

function rowCells(row: SweepRow): string[] {
  return [
    row.estimator,
    String(row.triangles),
    `${row.width}x${row.height}`,
    ms(row.frameMilliseconds),
    row.precomputeMilliseconds === null ? '' : ms(row.precomputeMilliseconds),
    percent(row.error.awayFromSilhouette.median),
    percent(row.error.awayFromSilhouette.p95),
    percent(row.error.awayFromSilhouette.rms),
    percent(row.error.all.median),
    percent(row.error.all.p95),
    percent(row.error.all.rms),
    percent(row.error.rejectedFraction),
  ];
}

const ROW_HEADERS = ['estimator', 'triangles', 'resolution', 'frame ms', 'CPU precompute ms', 'median (away)', 'p95 (away)', 'RMS (away)', 'median (all)', 'p95 (all)', 'RMS (all)', 'rejected'];

export function reportHtml(result: SweepResult): string {
  const surfaces = [...new Set(result.rows.map((r) => r.surface))];
  const table = (headers: string[], rows: string[][]) =>
    `<table><thead><tr>${headers.map((h) => `<th>${escapeHtml(h)}</th>`).join('')}</tr></thead><tbody>${rows.map((r) => `<tr>${r.map((c) => `<td>${escapeHtml(c)}</td>`).join('')}</tr>`).join('')}</tbody></table>`;
  const sections = surfaces.map((surface) => {
    const rows = result.rows.filter((r) => r.surface === surface);
    return `<section><h2>${escapeHtml(surface)}</h2>${plot(rows)}${table(ROW_HEADERS, rows.map(rowCells))}</section>`;
  });
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Curvature estimators: error against run time</title>
<style>body{font:14px/1.4 system-ui,sans-serif;margin:24px;max-width:1100px}table{border-collapse:collapse;margin:8px 0 24px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#f4f4f4}td:first-child{text-align:left}.pass{color:#080}.fail{color:#b00}</style></head><body>
<h1>Curvature estimators: error against run time</h1>
<p>Renderer: <code>${escapeHtml(result.renderer)}</code><br>Sweep "${escapeHtml(result.config.name)}", ${escapeHtml(result.date)}, ${result.seconds.toFixed(0)} s. Frame time: median of ${result.config.frames} frames (${escapeHtml(result.rows[0]?.timing ?? 'n/a')}), curvature view of the analytic surface. Errors: |estimate − truth| / (curvature scale × model radius) per covered pixel; "away" leaves out a ${result.config.bandPixels}-pixel band next to the silhouette, open borders and the image edge.</p>
<h2>Targets</h2>${table(['target', 'measured', 'limit', ''], result.targets.map((t) => [t.name, percent(t.measured), percent(t.limit), t.pass ? 'pass' : 'FAIL']))}
<h2>Invariance (shape-operator, sphere)</h2>${table(['case', 'median estimate', 'median error', 'change'], result.invariance.map((r) => [r.label, r.medianEstimate.toPrecision(6), percent(r.medianError), percent(r.change)]))}
${sections.join('\n')}
${result.pictureQuality ? pictureQualityHtml(result.pictureQuality) : ''}
${result.scale ? scaleHtml(result.scale) : ''}
</body></html>`;
}

export function reportCsv(result: SweepResult): string {
  const header = ['surface', 'estimator', 'tessellation', 'triangles', 'width', 'height', 'frame_ms', 'timing', 'precompute_ms', 'median_away', 'p95_away', 'rms_away', 'pixels_away', 'median_all', 'p95_all', 'rms_all', 'pixels_all', 'rejected_fraction'];
  const lines = result.rows.map((r) =>
    [r.surface, r.estimator, r.tessellation, r.triangles, r.width, r.height, r.frameMilliseconds, r.timing, r.precomputeMilliseconds ?? '', r.error.awayFromSilhouette.median, r.error.awayFromSilhouette.p95, r.error.awayFromSilhouette.rms, r.error.awayFromSilhouette.pixels, r.error.all.median, r.error.all.p95, r.error.all.rms, r.error.all.pixels, r.error.rejectedFraction].join(','),
  );
  return [header.join(','), ...lines].join('\n') + '\n';
}

/** The README's summary: per estimator, 40k-triangle (or largest) rows at the largest resolution. */
export function reportMarkdownSummary(result: SweepResult): string {
  const [width, height] = result.config.resolutions[result.config.resolutions.length - 1];
  const tessellation = result.config.tessellations.includes(40_000) ? 40_000 : result.config.tessellations[result.config.tessellations.length - 1];
  const rows = result.rows.filter((r) => r.width === width && r.height === height && r.tessellation === tessellation);
  const lines = [
    `Measured on \`${result.renderer}\`, ${result.date.slice(0, 10)}, ${tessellation} triangles at ${width}x${height}; median / 95th percentile relative error away from the silhouette, frame time median of ${result.config.frames} (${rows[0]?.timing ?? 'n/a'}).`,
    '',
    '| surface | estimator | median | p95 | median incl. silhouette | frame ms | CPU precompute ms |',
    '|---|---|---|---|---|---|---|',
    ...rows.map((r) => `| ${r.surface} | ${r.estimator} | ${percent(r.error.awayFromSilhouette.median)} | ${percent(r.error.awayFromSilhouette.p95)} | ${percent(r.error.all.median)} | ${ms(r.frameMilliseconds)} | ${r.precomputeMilliseconds === null ? '' : ms(r.precomputeMilliseconds)} |`),
    '',
    '| target | measured | limit | |',
    '|---|---|---|---|',
    ...result.targets.map((t) => `| ${t.name} | ${percent(t.measured)} | ${percent(t.limit)} | ${t.pass ? 'pass' : 'FAIL'} |`),
  ];
  if (result.pictureQuality) lines.push('', '## Picture quality', '', pictureQualityMarkdown(result.pictureQuality));
  if (result.scale) lines.push('', scaleMarkdown(result.scale));
  return lines.join('\n') + '\n';
}
