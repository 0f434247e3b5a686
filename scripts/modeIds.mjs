// The mode ids as the style folders declare them (src/modes/index.ts lists the folders, each
// src/modes/<style>/mode.ts its modes), for scripts that run in plain Node (without
// TypeScript), so that they never keep a copy of the list.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const modes = join(dirname(fileURLToPath(import.meta.url)), '../src/modes');
const index = readFileSync(join(modes, 'index.ts'), 'utf8');
const folders = [...index.matchAll(/from '\.\/([a-z-]+)\/mode\.ts'/g)].map((match) => match[1]);
if (folders.length === 0) throw new Error('scripts/modeIds.mjs: no style folders listed in src/modes/index.ts');
const order = index.match(/export const STYLES = \[([^\]]*)\]/);
if (!order) throw new Error('scripts/modeIds.mjs: no STYLES list in src/modes/index.ts');
const constants = new Map(
  folders.map((folder) => {
    const source = readFileSync(join(modes, folder, 'mode.ts'), 'utf8');
    const name = source.match(/export const (\w+) = \{/)?.[1];
    const list = source.match(/modes: \[([\s\S]*?)\n?\s*\],\n/)?.[1] ?? '';
    return [name, [...list.matchAll(/\bid: '([a-z-]+)'/g)].map((match) => match[1])];
  }),
);

export const MODE_IDS = [...order[1].matchAll(/\w+/g)].flatMap((match) => constants.get(match[0]) ?? []);
