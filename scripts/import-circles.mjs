// node scripts/import-circles.mjs [--runtime]: the import circles of src/ (strongly connected
// components of its import graph), type imports included unless --runtime; dynamic import()
// counts. Issue 27 asks that the layout adds none; this counts them before and after a change.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const src = join(dirname(fileURLToPath(import.meta.url)), '../src');
const runtimeOnly = process.argv.includes('--runtime');
const files = readdirSync(src, { recursive: true, encoding: 'utf8' }).filter((file) => file.endsWith('.ts'));

/** The src/ files a file imports (relative specifiers that name a .ts file). */
function importsOf(file) {
  const text = readFileSync(join(src, file), 'utf8');
  const specifiers = [
    ...[...text.matchAll(/^\s*(?:import|export)\s+(type\s+)?(?:[^'";]*?\s+from\s+)?['"]([^'"]+)['"]/gm)]
      .filter((match) => !(runtimeOnly && match[1]))
      .map((match) => match[2]),
    ...[...text.matchAll(/import\(\s*['"]([^'"]+)['"]\s*\)/g)].map((match) => match[1]),
  ];
  return specifiers
    .filter((specifier) => specifier.startsWith('.'))
    .map((specifier) => relative(src, resolve(src, dirname(file), specifier.replace(/\?.*$/, ''))))
    .filter((target) => target.endsWith('.ts') && existsSync(join(src, target)));
}

const graph = new Map(files.map((file) => [file, importsOf(file)]));

// Tarjan's strongly connected components; a component of more than one file is a circle
let counter = 0;
const index = new Map();
const low = new Map();
const stack = [];
const onStack = new Set();
const circles = [];
function visit(file) {
  index.set(file, counter);
  low.set(file, counter++);
  stack.push(file);
  onStack.add(file);
  for (const target of graph.get(file) ?? []) {
    if (!index.has(target)) {
      visit(target);
      low.set(file, Math.min(low.get(file), low.get(target)));
    } else if (onStack.has(target)) low.set(file, Math.min(low.get(file), index.get(target)));
  }
  if (low.get(file) !== index.get(file)) return;
  const component = [];
  let member;
  do {
    member = stack.pop();
    onStack.delete(member);
    component.push(member);
  } while (member !== file);
  if (component.length > 1) circles.push(component.sort());
}
for (const file of graph.keys()) if (!index.has(file)) visit(file);

console.log(`${circles.length} import circles in src/ (${runtimeOnly ? 'runtime imports' : 'type imports too'})`);
for (const circle of circles) console.log(`  ${circle.join(' <-> ')}`);
