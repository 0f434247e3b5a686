/** The README's speed and size region: written from a bench's results, the floor ratios first, every target after. */

import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { BENCH_BEGIN, BENCH_END, benchHeadline, withBenchHeadline } from '../../scripts/benchHeadline.mjs';

const results = {
  date: '2026-12-17T23:00:00.000Z',
  renderer: 'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)), SwiftShader driver)',
  machine: { cpus: 2 },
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

test('the headline gives the ratios to the floor, then one row per target with its result', () => {
  const text = benchHeadline(results);
  expect(text).toContain('SwiftShader, 2026-12-17, 2 cores, 1280x800, median of 7 interleaved loads');
  expect(text).toContain('**0.95x** (cold) and **0.71x** (warm)');
  expect(text).toContain('takes **1.49x** and **1.15x**');
  const rows = text.split('\n').filter((line) => line.startsWith('| ') && !line.startsWith('| target'));
  expect(rows).toEqual([
    '| start-up cold: ready() <= 1.1x the floor | 1.49x (667 vs 449 ms) | **FAIL** |',
    '| initial JS of the default scene <= 160 kB gzip | 160.0 kB \\| a pipe | pass |',
    '| smoothed normals sigma 2 on 1M triangles <= 1 s | 300 ms (--quick) | not evaluated |',
  ]);
});

test('only the region between the markers is rewritten; the README has them, once each', () => {
  const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
  expect(readme.split(BENCH_BEGIN)).toHaveLength(2);
  expect(readme.split(BENCH_END)).toHaveLength(2);
  const rewritten = withBenchHeadline(readme, results);
  expect(rewritten.slice(0, rewritten.indexOf(BENCH_BEGIN))).toBe(readme.slice(0, readme.indexOf(BENCH_BEGIN)));
  expect(rewritten.slice(rewritten.indexOf(BENCH_END))).toBe(readme.slice(readme.indexOf(BENCH_END)));
  expect(rewritten).toContain('**0.95x** (cold)');
  expect(() => withBenchHeadline('no markers here', results)).toThrow(/lacks the markers/);
});
