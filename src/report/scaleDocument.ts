/**
 * The scale section's output: its targets (issue 24, points 4 and 5) with their verdicts, as
 * Markdown and HTML for the report (scaleSweep.ts measures).
 */
import type { ScaleResult, ScaleTarget } from './scaleSweep.ts';

export const E_BAND: [number, number] = [0.8, 1.25];
export const MIN_REFERENCE_E = 0.001;
export const MIN_SIGMA_EDGE_LENGTHS = 1.5;
export const MAX_DIFFERENCE_RATIO = 2;
export const DIFFERENCE_SLACK = 0.001;
export const MAX_NOISE_GAIN = 1.5;

const f4 = (value: number) => (Number.isFinite(value) ? value.toFixed(4) : 'n/a');
const f2 = (value: number) => (Number.isFinite(value) ? value.toFixed(2) : 'n/a');

/** Issue 24's targets; one that cannot be measured here is n/a with the reason, never FAIL. */
export function scaleTargets(result: ScaleResult): ScaleTarget[] {
  const { config } = result;
  const targets: ScaleTarget[] = [];
  const reference = config.tessellations[config.tessellations.length - 1];
  const k = (t: number) => `${t / 1000}k`;
  for (const surface of config.surfaces) {
    const row = (t: number) => result.rows.find((r) => r.model === surface && r.tessellation === t);
    const ref = row(reference);
    if (!ref) continue;
    for (const t of config.bandTessellations) {
      const r = row(t);
      if (!r) continue;
      const ratio = r.e / ref.e;
      const name = `${surface}: E at ${k(t)} / E at ${k(reference)}`;
      const measured = `${f2(ratio)} (${f4(r.e)} / ${f4(ref.e)})`;
      const limit = `${E_BAND[0]}-${E_BAND[1]}`;
      if (!(ref.e >= MIN_REFERENCE_E))
        targets.push({ name, measured, limit, pass: null, note: `n/a: E at ${k(reference)} is ${f4(ref.e)} < ${MIN_REFERENCE_E}` });
      else if (!(r.mesh.sigmaEdgeLengths >= MIN_SIGMA_EDGE_LENGTHS))
        targets.push({ name, measured, limit, pass: null, note: `too coarse for sigma: it spans ${f2(r.mesh.sigmaEdgeLengths)} < ${MIN_SIGMA_EDGE_LENGTHS} mean edge lengths` });
      else targets.push({ name, measured, limit, pass: ratio >= E_BAND[0] && ratio <= E_BAND[1], note: `sigma spans ${f2(r.mesh.sigmaEdgeLengths)} edge lengths` });
    }
    const r = row(config.differenceTessellation);
    if (r && r.d !== null && r.dPlain !== null) {
      const limit = MAX_DIFFERENCE_RATIO * r.dPlain + DIFFERENCE_SLACK;
      targets.push({
        name: `${surface}: D at ${k(config.differenceTessellation)} <= ${MAX_DIFFERENCE_RATIO} D_plain + ${DIFFERENCE_SLACK}`,
        measured: `${f4(r.d)} (D_plain ${f4(r.dPlain)})`, limit: f4(limit), pass: r.d <= limit, note: '',
      });
    }
  }
  const two = result.twoResolutions.find((r) => r.variant === 'defaults');
  if (two) {
    targets.push({
      name: `${two.file} at ${two.triangles[0]} and ${two.triangles[1]} triangles: enhanced D / plain D`,
      measured: `${f2(two.ratio)} (${f4(two.enhanced)} / ${f4(two.plain)})`, limit: `${MAX_DIFFERENCE_RATIO}`, pass: two.ratio <= MAX_DIFFERENCE_RATIO, note: '',
    });
  } else if (config.scan) {
    targets.push({ name: `${config.scan} against its simplification: enhanced D / plain D`, measured: '', limit: `${MAX_DIFFERENCE_RATIO}`, pass: null, note: `n/a: ${result.skipped.join('; ')}` });
  } else {
    targets.push({ name: 'a scan against its simplification: enhanced D / plain D', measured: '', limit: `${MAX_DIFFERENCE_RATIO}`, pass: null, note: `n/a: the ${config.name} sweep loads no scan` });
  }
  for (const n of result.noise.filter((row) => row.variant === 'defaults')) {
    targets.push({
      name: `noisy ${n.surface} ${k(n.tessellation)} (${n.amplitudePercent} % of the radius): noise gain`,
      measured: `${f2(n.gain)} (${f4(n.noisyEnhanced)} / ${f4(n.noisyPlain)})`, limit: `${MAX_NOISE_GAIN}`, pass: n.gain <= MAX_NOISE_GAIN, note: '',
    });
  }
  return targets;
}

export const targetVerdict = (t: ScaleTarget): string => (t.pass === null ? t.note : `${t.pass ? 'PASS' : 'FAIL'}${t.note ? ` (${t.note})` : ''}`);

/** The section as markdown, for summary.md and the console. */
export function scaleMarkdown(result: ScaleResult): string {
  const lines = [
    `## Scale (issue 24): ${result.config.width}x${result.config.height}, default settings (sigma ${result.sigma} % of the model radius, detailSigma ${result.detailSigma} %), default camera`,
    '',
    '| model | tessellation | triangles | sigma / mean edge | E | D | D plain |',
    '|---|---|---|---|---|---|---|',
    ...result.rows.map(
      (r) => `| ${r.model} | ${r.tessellation ?? ''} | ${r.mesh.triangles} | ${f2(r.mesh.sigmaEdgeLengths)} | ${f4(r.e)} | ${r.d === null ? '' : f4(r.d)} | ${r.dPlain === null ? '' : f4(r.dPlain)} |`,
    ),
    '',
  ];
  if (result.noise.length) {
    lines.push('| noisy surface | triangles | noise (% of radius) | settings | E clean | mean dL enhanced | mean dL plain | noise gain |', '|---|---|---|---|---|---|---|---|');
    for (const n of result.noise)
      lines.push(`| ${n.surface} | ${n.mesh.triangles} | ${n.amplitudePercent} | ${n.variant} | ${f4(n.eClean)} | ${f4(n.noisyEnhanced)} | ${f4(n.noisyPlain)} | ${f2(n.gain)} |`);
    lines.push('');
  }
  if (result.twoResolutions.length) {
    lines.push('| scan pair | settings | triangles | sigma / mean edge | E | mean dL enhanced | mean dL plain | ratio |', '|---|---|---|---|---|---|---|---|');
    for (const t of result.twoResolutions)
      lines.push(`| ${t.file} | ${t.variant} | ${t.triangles.join(' / ')} | ${t.sigmaEdgeLengths.map(f2).join(' / ')} | ${t.e.map(f4).join(' / ')} | ${f4(t.enhanced)} | ${f4(t.plain)} | ${f2(t.ratio)} |`);
    lines.push('');
  }
  lines.push('| scale target | measured | limit | result |', '|---|---|---|---|', ...result.targets.map((t) => `| ${t.name} | ${t.measured} | ${t.limit} | ${targetVerdict(t)} |`));
  for (const s of result.skipped) lines.push('', `skipped: ${s}`);
  return lines.join('\n');
}

const escape = (text: string) => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The section for report.html: the markdown's tables as HTML tables. */
export function scaleHtml(result: ScaleResult): string {
  const out: string[] = [];
  let table: string[][] = [];
  const flush = () => {
    if (!table.length) return;
    const [head, , ...body] = table;
    out.push(`<table><thead><tr>${head.map((h) => `<th>${escape(h)}</th>`).join('')}</tr></thead><tbody>${body.map((r) => `<tr>${r.map((c) => `<td class="${/^PASS/.test(c) ? 'pass' : /^FAIL/.test(c) ? 'fail' : ''}">${escape(c)}</td>`).join('')}</tr>`).join('')}</tbody></table>`);
    table = [];
  };
  for (const line of scaleMarkdown(result).split('\n')) {
    if (line.startsWith('|')) table.push(line.slice(1, -1).split('|').map((c) => c.trim()));
    else {
      flush();
      if (line.startsWith('## ')) out.push(`<h2>${escape(line.slice(3))}</h2>`);
      else if (line) out.push(`<p>${escape(line)}</p>`);
    }
  }
  flush();
  return `<section>${out.join('\n')}</section>`;
}
