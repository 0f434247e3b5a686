// npm run measure:creases: the dihedral-angle survey behind the crease angle's default
// (tests/bench/creaseAngles.ts, bundled by Vite and run in Node). Edges above candidate
// crease angles on the shared scans and the built-in models, and fandisk's histogram.
// Models: $MODELS_DIR, else ../shared/models (each skipped with a message when absent).
import { build } from 'vite';
import { execFileSync } from 'node:child_process';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const outDir = resolve(root, 'node_modules/.cache/measure-creases');
await build({
  root,
  configFile: false,
  logLevel: 'warn',
  build: {
    ssr: resolve(root, 'tests/bench/creaseAngles.ts'),
    outDir,
    emptyOutDir: true,
    target: 'node20',
    rollupOptions: { output: { entryFileNames: 'creaseAngles.mjs' } },
  },
  ssr: { noExternal: true },
});
const modelsDir = resolve(root, process.env.MODELS_DIR ?? '../shared/models');
execFileSync(process.execPath, [resolve(outDir, 'creaseAngles.mjs'), modelsDir, ...process.argv.slice(2)], { stdio: 'inherit' });
