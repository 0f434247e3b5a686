// The style folders' two registries, written from the one hand-kept list src/modes/folders.txt
// (issue 27): src/modes/index.ts imports each folder's declaration (mode.ts, which the first
// frame needs) and src/modes/texts.ts its texts (texts.ts, loaded after the first frame). Two
// files because the viewer's first download carries no texts (issue 14); written, so that a
// new style is its folder and one line. Plain Node: the Vite config, the scripts and the unit
// test (tests/unit/modeIndex.spec.ts) all use it, and nothing of it reaches the page.
//   node scripts/modeIndex.mjs           rewrite the two files where stale
//   node scripts/modeIndex.mjs --check   fail, naming them, when either is stale
// npm run docs runs it (docs:check with --check), and so does every Vite build and dev server
// (scripts/vite/modeIndex.ts).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const project = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const FOLDER_LIST = 'src/modes/folders.txt';

/** The style folders in folders.txt's order (# starts a comment line). Throws on a folder without its mode.ts and texts.ts. */
export function modeFolders(root = project) {
  const folders = readFileSync(join(root, FOLDER_LIST), 'utf8')
    .split('\n')
    .map((line) => line.trim())
    .filter((line) => line !== '' && !line.startsWith('#'));
  const problems = [];
  for (const folder of folders) {
    if (!/^[a-z][a-z0-9]*(-[a-z0-9]+)*$/.test(folder)) problems.push(`"${folder}" is not a style id (lower case, words joined by -)`);
    else
      for (const [file, name] of [
        ['mode.ts', constantOf(folder)],
        ['texts.ts', `${constantOf(folder)}_TEXTS`],
      ]) {
        const path = join(root, 'src/modes', folder, file);
        if (!existsSync(path)) problems.push(`src/modes/${folder}/${file} is missing`);
        else if (!new RegExp(`export const ${name}\\b`).test(readFileSync(path, 'utf8')))
          problems.push(`src/modes/${folder}/${file} does not export ${name}`);
      }
  }
  if (new Set(folders).size !== folders.length) problems.push('a folder is listed twice');
  if (problems.length > 0) throw new Error(`${FOLDER_LIST}: ${problems.join('; ')}`);
  return folders;
}

/** The constant a folder's mode.ts exports (texts.ts: with _TEXTS): BLINN_PHONG for blinn-phong. */
export const constantOf = (folder) => folder.toUpperCase().replaceAll('-', '_');

const HEADER = (what) =>
  `/**\n * ${what}\n * Written by scripts/modeIndex.mjs from src/modes/folders.txt (the style folders, one a line,\n` +
  ` * in the modes' order): do not edit; a new style is its folder and its line there\n * (docs/adding-a-mode.md).\n */\n`;

function registry(folders, file, suffix, list, what) {
  const imports = folders.map((folder) => `import { ${constantOf(folder)}${suffix} } from './${folder}/${file}';\n`).join('');
  const entries = folders.map((folder) => `  ${constantOf(folder)}${suffix},\n`).join('');
  return `${HEADER(what)}${imports}\nexport const ${list} = [\n${entries}] as const;\n`;
}

/** The two files as they should be: [{ file, text }], paths relative to the root. */
export async function modeIndexFiles(root = project) {
  // formatted as npm run format would (prettier loaded only here: scripts/modeIds.mjs reads the list alone)
  const prettier = await import('prettier');
  const folders = modeFolders(root);
  const files = [
    {
      file: 'src/modes/index.ts',
      text: registry(
        folders,
        'mode.ts',
        '',
        'STYLES',
        "The style folders' declarations (mode.ts), which the first frame needs; their texts are texts.ts's.",
      ),
    },
    {
      file: 'src/modes/texts.ts',
      text: registry(
        folders,
        'texts.ts',
        '_TEXTS',
        'STYLE_TEXTS',
        "The style folders' texts (texts.ts: source, tooltips, when each parameter acts), apart from\n * index.ts because the viewer's first download carries no texts: only the panel and the docs\n * import this (issue 14).",
      ),
    },
  ];
  return Promise.all(
    files.map(async ({ file, text }) => {
      const path = join(root, file);
      const options = (await prettier.resolveConfig(path)) ?? {};
      return { file, text: await prettier.format(text, { ...options, filepath: path }) };
    }),
  );
}

/** Rewrites (or, with 'check', only finds) the stale ones: { stale, written }. */
export async function updateModeIndex(root = project, mode = 'write') {
  const stale = [];
  for (const { file, text } of await modeIndexFiles(root)) {
    const path = join(root, file);
    if (existsSync(path) && readFileSync(path, 'utf8') === text) continue;
    stale.push(file);
    if (mode === 'write') writeFileSync(path, text);
  }
  return { stale, written: mode === 'write' ? stale : [] };
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  const check = process.argv.includes('--check');
  try {
    const { stale } = await updateModeIndex(project, check ? 'check' : 'write');
    for (const file of stale)
      console.error(`modes: ${file} ${check ? `is stale: run \`npm run docs\` (or node scripts/modeIndex.mjs)` : 'rewritten'}`);
    if (check && stale.length) process.exit(1);
    if (!stale.length) console.log(`modes: src/modes/index.ts and texts.ts match ${FOLDER_LIST}`);
  } catch (error) {
    console.error(`modes: ${error instanceof Error ? error.message : String(error)}`);
    process.exit(1);
  }
}
