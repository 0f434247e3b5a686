// The measured speed and size: in the README the start-up against the bare three.js floor
// and how many targets pass; in docs/benchmarks.md every target `npm run bench` checks. A
// full `npm run bench` rewrites both regions from its results; `--quick` never does (its
// sizes are not the targets' sizes).
import { replaceRegion } from './readmeRegion.mjs';

export const BENCH_BEGIN = '<!-- bench-headline:begin (npm run bench rewrites this) -->';
export const BENCH_END = '<!-- bench-headline:end -->';
export const TARGETS_BEGIN = '<!-- bench-targets:begin (npm run bench rewrites this) -->';
export const TARGETS_END = '<!-- bench-targets:end -->';

const times = (ratio) => (Number.isFinite(ratio) ? `${ratio.toFixed(2)}x` : 'n/a');

function runDescription(results) {
  const renderer = results.renderer.includes('SwiftShader') ? 'SwiftShader' : results.renderer;
  return `\`npm run bench\` on ${renderer}, ${results.date.slice(0, 10)}, ${results.machine.cpus} cores`;
}

/** The README's paragraph: the start-up ratios to the floor, then the targets' tally. */
export function benchHeadline(results) {
  const { cold, warm } = results.startup.summary;
  const evaluated = results.targets.filter((t) => t.pass !== null);
  const failed = evaluated.filter((t) => !t.pass);
  return (
    `Measured by ${runDescription(results)}, ${results.startup.viewport.width}x${results.startup.viewport.height}, ` +
    `median of ${results.startup.runs} interleaved loads: from navigation start, the first picture of the model takes ` +
    `**${times(cold.firstPictureToFloor)}** (cold) and **${times(warm.firstPictureToFloor)}** (warm) the time a bare three.js page takes ` +
    `to draw an 80k-triangle Phong sphere once, and the final enhanced frame (\`ready()\`) **${times(cold.readyToFloor)}** and ` +
    `**${times(warm.readyToFloor)}**. ${evaluated.length - failed.length} of ${evaluated.length} targets pass` +
    (failed.length ? `; not met: ${failed.map((t) => `${t.name} (${t.measured.replace(/ \(.*$/, '')})`).join('; ')}` : '') +
    `. Every target: [docs/benchmarks.md](docs/benchmarks.md#the-last-full-run).`
  );
}

/** docs/benchmarks.md's table: every target, what was measured, and its result. */
export function benchTargets(results) {
  const rows = results.targets.map(
    (t) =>
      `| ${t.name.replaceAll('|', '\\|')} | ${t.measured.replaceAll('|', '\\|')} | ${t.pass === null ? 'not evaluated' : t.pass ? 'pass' : '**FAIL**'} |`,
  );
  return [
    `Measured by ${runDescription(results)}, in ${results.seconds.toFixed(0)} s.`,
    '',
    '| target | measured | result |',
    '|---|---|---|',
    ...rows,
  ].join('\n');
}

/** The README with its region rewritten from `results`. */
export function withBenchHeadline(readme, results) {
  return replaceRegion(readme, BENCH_BEGIN, BENCH_END, benchHeadline(results));
}

/** docs/benchmarks.md with its targets region rewritten from `results`. */
export function withBenchTargets(doc, results) {
  return replaceRegion(doc, TARGETS_BEGIN, TARGETS_END, benchTargets(results));
}
