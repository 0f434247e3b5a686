// npm run docs: rewrite the generated tables in README.md and docs/*.md from the code.
// npm run docs:check (part of npm test): fail, naming them, when any is stale, and when the
// README's src/ folder table does not match the folders.
// The generator is TypeScript importing src/settings; Node 20 cannot strip types, so it is
// loaded through Vite's module runner (a devDependency already).
import { runnerImport } from 'vite';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

// --root DIR: the docs of another checkout (the unit test uses a scratch copy).
const project = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const rootIndex = process.argv.indexOf('--root');
const root = rootIndex > 0 ? resolve(process.argv[rootIndex + 1]) : project;
const check = process.argv.includes('--check');
const { module } = await runnerImport(resolve(project, 'scripts/docs/updateDocs.ts'), {
  root: project,
  configFile: false,
  logLevel: 'error',
});
const result = module.updateDocs(root, check ? 'check' : 'write');

for (const problem of result.problems) console.error(`docs: ${problem}`);
if (check) {
  for (const stale of result.stale) console.error(`docs: stale generated table ${stale}`);
  if (result.stale.length) console.error('docs: run `npm run docs` to regenerate them');
  if (result.stale.length || result.problems.length) process.exit(1);
  console.log('docs: generated tables are current');
} else {
  for (const file of result.written) console.log(`docs: rewrote ${file}`);
  if (!result.written.length) console.log('docs: nothing to rewrite');
  if (result.problems.length) process.exit(1);
}
