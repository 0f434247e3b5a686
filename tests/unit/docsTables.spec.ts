/**
 * The generated tables of README.md and docs/*.md: they match the code, a stale one fails the
 * check (in the logic and in the `npm run docs:check` command itself), and the README's
 * src/ folder table must name exactly the folders that exist.
 */

import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { SETTINGS_SCHEMA, SETTING_KEYS } from '../../src/settings/Settings.ts';
import { SETTINGS_HELP } from '../../src/settings/settingsHelp.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { MODES } from '../../src/settings/modes.ts';
import { docTables, formatNumber } from '../../scripts/docs/docTables.ts';
import { updateRegions } from '../../scripts/docs/regions.ts';
import { docFiles, sourceFolders, updateDocs } from '../../scripts/docs/updateDocs.ts';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const readDocs = () => new Map(docFiles(root).map((file) => [file, readFileSync(join(root, file), 'utf8')]));

/** The docs with one file's text changed. */
function withChange(file: string, change: (text: string) => string): Map<string, string> {
  const files = readDocs();
  const before = files.get(file)!;
  const after = change(before);
  expect(after, `the change to ${file} must change something`).not.toBe(before);
  files.set(file, after);
  return files;
}

test('the checked-in docs are current: no stale table, no problem', () => {
  const result = updateDocs(root, 'check');
  expect(result.problems).toEqual([]);
  expect(result.stale).toEqual([]);
});

test('a stale region fails the check, and regenerating restores the table', () => {
  const original = readFileSync(join(root, 'README.md'), 'utf8');
  // a hand edit inside the generated modes table: Gooch on a different key
  const files = withChange('README.md', (text) => text.replace('| `5` | `enhanced-gooch` |', '| `G` | `enhanced-gooch` |'));
  const result = updateDocs(root, 'check', files);
  expect(result.stale).toEqual(['README.md: modes']);
  const regenerated = updateRegions(files.get('README.md')!, docTables(), 'README.md');
  expect(regenerated.text).toBe(original);
});

test('every parameter has a row with its label, range, default and help', () => {
  const api = readFileSync(join(root, 'docs/api.md'), 'utf8');
  for (const key of SETTING_KEYS) {
    const spec = SETTINGS_SCHEMA[key];
    const line = api.split('\n').find((l) => l.startsWith(`| \`${key}\` |`));
    expect(line, key).toBeDefined();
    const cells = line!.slice(2, -2).split(/ (?<!\\)\| /);
    expect(cells[1], key).toBe(spec.label);
    if (spec.kind === 'number') expect(cells[2], key).toBe(`${formatNumber(spec.min)} .. ${formatNumber(spec.max)}`);
    const fallback = DEFAULT_SETTINGS[key];
    expect(cells[3], key).toBe(typeof fallback === 'number' ? formatNumber(fallback) : `\`${fallback === '' ? "''" : String(fallback)}\``);
    expect(cells[4].replace(/\\\|/g, '|'), key).toBe(SETTINGS_HELP[key]);
  }
  expect(formatNumber(1_000_000)).toBe('1e6');
  expect(formatNumber(1e-6)).toBe('1e-6');
  expect(formatNumber(1.05)).toBe('1.05');
});

test('the mode table lists each mode once, by key', () => {
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  for (const mode of MODES) {
    const rows = readme.split('\n').filter((l) => l.startsWith(`| \`${mode.key.toUpperCase()}\` | \`${mode.id}\` | ${mode.label} |`));
    expect(rows, mode.id).toHaveLength(1);
  }
});

test('the src/ folder table must match the folders', () => {
  expect(sourceFolders(root)).toContain('src/geometry/');
  const missing = updateDocs(
    root,
    'check',
    withChange('README.md', (text) => text.replace(/^\| `src\/ui\/` \|.*\n/m, '')),
  );
  expect(missing.problems).toEqual(['README.md: the "src-folders" table does not mention src/ui/']);
  const extra = updateDocs(
    root,
    'check',
    withChange('README.md', (text) => text.replace('| `src/ui/` |', '| `src/interface/` |')),
  );
  expect(extra.problems).toEqual([
    'README.md: the "src-folders" table does not mention src/ui/',
    'README.md: the "src-folders" table names src/interface/, which does not exist',
  ]);
});

test('broken markers, unknown regions and unplaced tables are reported', () => {
  const unclosed = updateDocs(
    root,
    'check',
    withChange('docs/method.md', (text) => text.replace(/(<!-- generated:seed-preset -->[\s\S]*?)<!-- \/generated -->/, '$1')),
  );
  expect(unclosed.problems.some((p) => p.startsWith('docs/method.md: 1 "<!-- generated:... -->" and 0'))).toBe(true);
  // with its region broken, the seed table is in no file any more
  expect(unclosed.problems).toContain(
    'the generated table "seed-preset" is in no file (add <!-- generated:seed-preset --><!-- /generated --> where it belongs)',
  );
  const unknown = updateDocs(
    root,
    'check',
    withChange('docs/method.md', (text) => `${text}\n<!-- generated:colours -->\n<!-- /generated -->\n`),
  );
  expect(unknown.problems).toEqual(['docs/method.md: region "generated:colours" has no generator (known: modes, parameters, seed-preset)']);
});

test('npm run docs:check exits 1 on a stale copy and npm run docs repairs it', () => {
  const scratch = mkdtempSync(join(tmpdir(), 'docs-check-'));
  try {
    cpSync(join(root, 'README.md'), join(scratch, 'README.md'));
    cpSync(join(root, 'docs'), join(scratch, 'docs'), { recursive: true, filter: (path) => !path.endsWith('.png') });
    for (const folder of sourceFolders(root)) mkdirSync(join(scratch, folder), { recursive: true });
    const script = join(root, 'scripts/docs-tables.mjs');
    const run = (...args: string[]) => {
      try {
        return {
          status: 0,
          stderr: '',
          stdout: execFileSync(process.execPath, [script, '--root', scratch, ...args], { encoding: 'utf8', stdio: 'pipe' }),
        };
      } catch (error) {
        const failed = error as { status: number; stderr: string; stdout: string };
        return { status: failed.status, stderr: failed.stderr, stdout: failed.stdout };
      }
    };
    expect(run('--check').status).toBe(0);

    const api = join(scratch, 'docs/api.md');
    const original = readFileSync(api, 'utf8');
    writeFileSync(
      api,
      original.replace('| `sigma` | sigma (% of model radius) | 0 .. 10 | 4.8 |', '| `sigma` | sigma (% of model radius) | 0 .. 10 | 3 |'),
    );
    const stale = run('--check');
    expect(stale.status).toBe(1);
    expect(stale.stderr).toContain('stale generated table docs/api.md: parameters');

    expect(run().stdout).toContain('rewrote docs/api.md');
    expect(readFileSync(api, 'utf8')).toBe(original);
    expect(run('--check').status).toBe(0);
  } finally {
    rmSync(scratch, { recursive: true, force: true });
  }
});
