/**
 * Applies the generated tables to README.md and docs/*.md, or checks that they are current,
 * and checks the hand-written src/ folder table against the folders that exist.
 */
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { docTables } from './docTables.ts';
import { compareListed, listedEntries, updateRegions } from './regions.ts';

export interface DocsResult {
  /** "file: region" for each region whose content was (check: would be) rewritten. */
  stale: string[];
  /** Files written (write mode only). */
  written: string[];
  /** Anything a rewrite cannot fix: broken markers, unknown regions, unused tables, folder table. */
  problems: string[];
}

/** The Markdown files that may hold regions, relative to the project root. */
export function docFiles(root: string): string[] {
  const docs = readdirSync(join(root, 'docs')).filter((name) => name.endsWith('.md')).sort();
  return ['README.md', ...docs.map((name) => `docs/${name}`)];
}

/** The src/ folders, as the folder table names them: `src/name/`. */
export function sourceFolders(root: string): string[] {
  return readdirSync(join(root, 'src'), { withFileTypes: true })
    .filter((entry) => entry.isDirectory())
    .map((entry) => `src/${entry.name}/`)
    .sort();
}

/**
 * `files` maps a path to its text (read from `root` when not given), so a test can pass a
 * stale copy without touching the tree. Write mode writes only files that changed.
 */
export function updateDocs(root: string, mode: 'write' | 'check', files?: ReadonlyMap<string, string>): DocsResult {
  const tables = docTables();
  const texts = files ?? new Map(docFiles(root).map((file) => [file, readFileSync(join(root, file), 'utf8')]));
  const result: DocsResult = { stale: [], written: [], problems: [] };
  const used = new Set<string>();
  for (const [file, text] of texts) {
    const update = updateRegions(text, tables, file);
    update.found.forEach((name) => used.add(name));
    result.stale.push(...update.stale.map((name) => `${file}: ${name}`));
    result.problems.push(...update.problems);
    for (const [name, listed] of listedEntries(text)) {
      if (name !== 'src-folders') result.problems.push(`${file}: unknown listed region "${name}"`);
      else result.problems.push(...compareListed(file, name, listed, sourceFolders(root)));
    }
    if (mode === 'write' && update.text !== text) {
      writeFileSync(join(root, file), update.text);
      result.written.push(file);
    }
  }
  for (const name of tables.keys()) if (!used.has(name)) result.problems.push(`the generated table "${name}" is in no file (add <!-- generated:${name} --><!-- /generated --> where it belongs)`);
  return result;
}
