/**
 * No new import circles (issue 27): scripts/import-circles.mjs counts them in src/, type
 * imports included, and only the ones listed here remain (the list may only shrink). And
 * the floors keep their direction: settings/ and modes/ import nothing of render/ or ui/,
 * render/ nothing of app/.
 */
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

// in src/geometry/ and src/loaders/, which this work did not touch
const KNOWN_CIRCLES = [
  'geometry/coarseGrid.ts <-> geometry/coarseTransfer.ts',
  'geometry/surfaceGaussian.ts <-> geometry/twoLevelGaussian.ts',
  'loaders/parseGltf.ts <-> loaders/parseModel.ts',
];

test('src/ has no import circle but the listed ones, type imports included', () => {
  const output = execFileSync(process.execPath, [join(root, 'scripts/import-circles.mjs')], { encoding: 'utf8' });
  const circles = output
    .split('\n')
    .slice(1)
    .map((line) => line.trim())
    .filter(Boolean);
  expect(output).toMatch(/^\d+ import circles in src\/ \(type imports too\)/);
  expect(circles.filter((circle) => !KNOWN_CIRCLES.includes(circle))).toEqual([]);
  for (const circle of KNOWN_CIRCLES) expect(circles, `${circle} is gone: take it off the list`).toContain(circle);
});

test('settings/ and modes/ import nothing of render/ or ui/, render/ nothing of app/', () => {
  const src = join(root, 'src');
  for (const [folder, forbidden] of [
    ['settings', /\.\.\/(render|ui)\//],
    ['modes', /\.\.\/(render|ui)\//],
    ['render', /\.\.\/app\//],
  ] as const) {
    const files = readdirSync(join(src, folder), { recursive: true, encoding: 'utf8' }).filter((name) => name.endsWith('.ts'));
    expect(files.length).toBeGreaterThan(3);
    for (const file of files)
      for (const match of readFileSync(join(src, folder, file), 'utf8').matchAll(/(?:from\s+|import\s*\(\s*)['"]([^'"]+)['"]/g))
        expect(match[1], `${folder}/${file}`).not.toMatch(forbidden);
  }
});
