// The mode ids as the style folders declare them (src/modes/folders.txt lists the folders, each
// src/modes/<style>/mode.ts its modes), for scripts that run in plain Node (without
// TypeScript), so that they never keep a copy of the list.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { modeFolders } from './modeIndex.mjs';

const modes = join(dirname(fileURLToPath(import.meta.url)), '../src/modes');

export const MODE_IDS = modeFolders().flatMap((folder) => {
  const source = readFileSync(join(modes, folder, 'mode.ts'), 'utf8');
  const list = source.match(/modes: \[([\s\S]*?)\n?\s*\],\n/)?.[1];
  if (list === undefined) throw new Error(`scripts/modeIds.mjs: no modes list in src/modes/${folder}/mode.ts`);
  return [...list.matchAll(/\bid: '([a-z-]+)'/g)].map((match) => match[1]);
});
