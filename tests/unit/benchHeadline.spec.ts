/** The measured speed and size: the README's paragraph and docs/benchmarks.md's table, written from a bench's results. */

import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import {
  BENCH_BEGIN,
  BENCH_END,
  TARGETS_BEGIN,
  TARGETS_END,
  benchHeadline,
  benchTargets,
  withBenchHeadline,
  withBenchTargets,
} from '../../scripts/benchHeadline.mjs';

const results = {
  date: '2026-12-17T23:00:00.000Z',
  renderer: 'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)), SwiftShader driver)',
  machine: { cpus: 2 },
  seconds: 1012.4,
  startup: {
    runs: 7,
    viewport: { width: 1280, height: 800 },
    summary: {
      cold: { firstPictureToFloor: 0.95, readyToFloor: 1.49 },
      warm: { firstPictureToFloor: 0.71, readyToFloor: 1.15 },
    },
  },
  targets: [
    { name: 'start-up cold: ready() <= 1.1x the floor', measured: '1.49x (667 vs 449 ms)', pass: false },
    { name: 'initial JS of the default scene <= 160 kB gzip', measured: '160.0 kB | a pipe', pass: true },
    { name: 'smoothed normals sigma 2 on 1M triangles <= 1 s', measured: '300 ms (--quick)', pass: null },
  ],
};

test('the README paragraph gives the ratios to the floor, and names the targets not met', () => {
  const text = benchHeadline(results);
  expect(text).toContain('`npm run bench` on SwiftShader, 2026-12-17, 2 cores, 1280x800, median of 7 interleaved loads');
  expect(text).toContain('**0.95x** (cold) and **0.71x** (warm)');
  expect(text).toContain('(`ready()`) **1.49x** and **1.15x**');
  expect(text).toContain('1 of 2 targets pass; not met: start-up cold: ready() <= 1.1x the floor (1.49x).');
  expect(text.split('\n')).toHaveLength(1);
});

test('the docs table has one row per target with its result', () => {
  const rows = benchTargets(results)
    .split('\n')
    .filter((line) => line.startsWith('| ') && !line.startsWith('| target'));
  expect(rows).toEqual([
    '| start-up cold: ready() <= 1.1x the floor | 1.49x (667 vs 449 ms) | **FAIL** |',
    '| initial JS of the default scene <= 160 kB gzip | 160.0 kB \\| a pipe | pass |',
    '| smoothed normals sigma 2 on 1M triangles <= 1 s | 300 ms (--quick) | not evaluated |',
  ]);
  expect(benchTargets(results)).toContain('in 1012 s.');
});

for (const [file, begin, end, rewrite] of [
  ['README.md', BENCH_BEGIN, BENCH_END, withBenchHeadline],
  ['docs/benchmarks.md', TARGETS_BEGIN, TARGETS_END, withBenchTargets],
] as const)
  test(`only the region between the markers of ${file} is rewritten; it has them, once each`, () => {
    const text = readFileSync(new URL(`../../${file}`, import.meta.url), 'utf8');
    expect(text.split(begin)).toHaveLength(2);
    expect(text.split(end)).toHaveLength(2);
    const rewritten = rewrite(text, results);
    expect(rewritten.slice(0, rewritten.indexOf(begin))).toBe(text.slice(0, text.indexOf(begin)));
    expect(rewritten.slice(rewritten.indexOf(end))).toBe(text.slice(text.indexOf(end)));
    expect(rewritten).toContain('2026-12-17');
    expect(() => rewrite('no markers here', results)).toThrow(/lacks the markers/);
  });
