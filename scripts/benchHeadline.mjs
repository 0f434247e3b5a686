// The README's measured speed and size: the start-up against the bare three.js floor as the
// headline, then every target `npm run bench` checks, from its results. A full `npm run bench`
// rewrites the README region; `--quick` never does (its sizes are not the targets' sizes).
import { replaceRegion } from './readmeRegion.mjs';

export const BENCH_BEGIN = '<!-- bench-headline:begin (npm run bench rewrites this) -->';
export const BENCH_END = '<!-- bench-headline:end -->';

const times = (ratio) => (Number.isFinite(ratio) ? `${ratio.toFixed(2)}x` : 'n/a');

/** Markdown: one sentence of the start-up ratios, then the targets table. */
export function benchHeadline(results) {
  const { cold, warm } = results.startup.summary;
  const day = results.date.slice(0, 10);
  const sentence =
    `Measured by \`npm run bench\` on ${results.renderer.includes('SwiftShader') ? 'SwiftShader' : results.renderer}, ${day}, ` +
    `${results.machine.cpus} cores, ${results.startup.viewport.width}x${results.startup.viewport.height}, ` +
    `median of ${results.startup.runs} interleaved loads. From navigation start, the first picture of the model takes ` +
    `**${times(cold.firstPictureToFloor)}** (cold) and **${times(warm.firstPictureToFloor)}** (warm) the time a bare three.js page takes ` +
    `to draw an 80k-triangle Phong sphere once; the final enhanced frame (\`ready()\`) takes **${times(cold.readyToFloor)}** and ` +
    `**${times(warm.readyToFloor)}**. How each figure is taken: [docs/benchmarks.md](docs/benchmarks.md).`;
  const rows = results.targets.map(
    (t) =>
      `| ${t.name.replaceAll('|', '\\|')} | ${t.measured.replaceAll('|', '\\|')} | ${t.pass === null ? 'not evaluated' : t.pass ? 'pass' : '**FAIL**'} |`,
  );
  return [sentence, '', '| target | measured | result |', '|---|---|---|', ...rows].join('\n');
}

/** The README text with its bench region rewritten from `results`. */
export function withBenchHeadline(readme, results) {
  return replaceRegion(readme, BENCH_BEGIN, BENCH_END, benchHeadline(results));
}
