/**
 * No import circles (issue 27): scripts/import-circles.mjs counts them in src/, type imports
 * included, and finds none. And the floors keep their direction: settings/ and modes/ import
 * nothing of render/ or ui/, render/ nothing of app/.
 */
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

test('src/ has no import circle, type imports included', () => {
  const output = execFileSync(process.execPath, [join(root, 'scripts/import-circles.mjs')], { encoding: 'utf8' });
  const circles = output
    .split('\n')
    .slice(1)
    .map((line) => line.trim())
    .filter(Boolean);
  expect(output).toMatch(/^0 import circles in src\/ \(type imports too\)/);
  expect(circles).toEqual([]);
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
