// The README's headline table of the picture-quality sweep: for the default model and the
// scans (the analytic surfaces are in docs/picture-quality.md), the old default
// (shape-operator) against the new one, from the sweep's picture-quality.csv. `npm run
// report` (full sweep) rewrites the README region.

import { replaceRegion } from '../readmeRegion.mjs';

const BEGIN = '<!-- picture-quality-headline:begin (npm run report rewrites this) -->';
const END = '<!-- picture-quality-headline:end -->';

function parseCsv(csv) {
  const [header, ...lines] = csv.trim().split('\n');
  const names = header.split(',');
  return lines.map((line) => Object.fromEntries(line.split(',').map((value, i) => [names[i], value])));
}

const fixed = (value, digits = 2) => (value === '' || value === undefined || !Number.isFinite(Number(value)) ? 'n/a' : Number(value).toFixed(digits));

/** Markdown table: model, triangles, blockiness / facet contrast / roughness vs reference, old default -> new. */
export function headlineTable(csv, oldDefault, newDefault) {
  const rows = parseCsv(csv);
  // the analytic surfaces are named by size ("sphere 2.5k"): docs/picture-quality.md has them
  const models = [...new Set(rows.map((r) => r.model))].filter((model) => !/ [\d.]+k$/.test(model));
  const lines = [
    `| model | triangles | quad blockiness (≤ 1.05) | facet contrast (≤ 1.15) | roughness / vertex-exact (≤ 1.2) |`,
    '|---|---|---|---|---|',
  ];
  for (const model of models) {
    const of = (estimator) => rows.find((r) => r.model === model && r.estimator === estimator);
    const before = of(oldDefault);
    const after = of(newDefault);
    if (!before || !after) continue;
    const pair = (key) => `${fixed(before[key])} → **${fixed(after[key])}**`;
    lines.push(`| ${model} | ${after.triangles} | ${pair('blockiness')} | ${pair('facet_contrast')} | ${pair('roughness_over_reference')} |`);
  }
  return lines.join('\n');
}

/** The README text with its headline region replaced; throws when the markers are missing. */
export function withHeadline(readme, table, note) {
  return replaceRegion(readme, BEGIN, END, `${note}\n\n${table}`);
}
