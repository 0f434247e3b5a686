/**
 * Adding a style is its folder and its line in src/modes/folders.txt (issue 27): the two
 * registries, src/modes/index.ts (the declarations) and src/modes/texts.ts (the texts, apart
 * so that the first download carries none), are written from that list by
 * scripts/modeIndex.mjs. This fails when they are stale, i.e. edited by hand or not rewritten
 * after the list changed.
 */
import { test, expect } from '@playwright/test';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { modeFolders, modeIndexFiles, updateModeIndex } from '../../scripts/modeIndex.mjs';
import { STYLES } from '../../src/modes/index.ts';
import { STYLE_TEXTS } from '../../src/modes/texts.ts';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

test('src/modes/index.ts and texts.ts are as scripts/modeIndex.mjs writes them from folders.txt (else: npm run docs)', async () => {
  for (const { file, text } of await modeIndexFiles(root)) expect(readFileSync(join(root, file), 'utf8'), `${file} is stale`).toBe(text);
});

test("the registries list folders.txt's folders in its order: the seed's styles, the peers, then the MatCap", () => {
  const folders = modeFolders(root);
  expect(STYLES.map((style) => style.style)).toEqual(folders);
  expect(STYLE_TEXTS.map((texts) => texts.style)).toEqual(folders);
  expect(folders.slice(0, 4)).toEqual(['lambert', 'blinn-phong', 'toon', 'gooch']);
  expect(folders.at(-1)).toBe('matcap');
});

test("a style's line in folders.txt is one import and one entry in each registry; a folder without its files is named", async () => {
  const scratch = mkdtempSync(join(tmpdir(), 'mode-index-'));
  try {
    cpSync(join(root, 'src/modes'), join(scratch, 'src/modes'), { recursive: true });
    cpSync(join(root, '.prettierrc.json'), join(scratch, '.prettierrc.json'));
    const list = join(scratch, 'src/modes/folders.txt');
    writeFileSync(list, `${readFileSync(list, 'utf8')}my-style\n`);
    await expect(updateModeIndex(scratch, 'check')).rejects.toThrow('src/modes/my-style/mode.ts is missing');
    mkdirSync(join(scratch, 'src/modes/my-style'));
    writeFileSync(join(scratch, 'src/modes/my-style/mode.ts'), 'export const MY_STYLE = {};\n');
    writeFileSync(join(scratch, 'src/modes/my-style/texts.ts'), 'export const MY_STYLE_TEXTS = {};\n');
    const { stale } = await updateModeIndex(scratch, 'write');
    expect(stale).toEqual(['src/modes/index.ts', 'src/modes/texts.ts']);
    const index = readFileSync(join(scratch, 'src/modes/index.ts'), 'utf8');
    expect(index).toContain("import { MY_STYLE } from './my-style/mode.ts';\n");
    expect(index).toContain('  MATCAP,\n  MY_STYLE,\n] as const;');
    const texts = readFileSync(join(scratch, 'src/modes/texts.ts'), 'utf8');
    expect(texts).toContain("import { MY_STYLE_TEXTS } from './my-style/texts.ts';\n");
    expect(texts).toContain('  MATCAP_TEXTS,\n  MY_STYLE_TEXTS,\n] as const;');
    expect((await updateModeIndex(scratch, 'check')).stale).toEqual([]);
  } finally {
    rmSync(scratch, { recursive: true, force: true });
  }
});
