// The mode ids as src/settings/modes.ts lists them, for scripts that run in plain Node
// (without TypeScript), so that they never keep a copy of the list.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const source = readFileSync(join(dirname(fileURLToPath(import.meta.url)), '../src/settings/modes.ts'), 'utf8');
const list = source.match(/export const MODE_IDS = \[([^\]]*)\]/);
if (!list) throw new Error('scripts/modeIds.mjs: no MODE_IDS list in src/settings/modes.ts');

export const MODE_IDS = [...list[1].matchAll(/'([a-z-]+)'/g)].map((match) => match[1]);
