// npm run bench:load: parse + prepare time and peak memory for each shared model and a
// generated 1M-triangle mesh, and our weld + normals against three's mergeVertices +
// computeVertexNormals on the same soups. Each case runs in a fresh Node process (so its
// peak RSS is its own); the ratio is measured side by side, alternating, in one process.
// Models: $MODELS_DIR, else ../shared/models (skipped with a message when absent).
import { build } from 'vite';
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const outDir = resolve(root, 'node_modules/.cache/bench-load');
await build({
  root,
  configFile: false,
  logLevel: 'warn',
  build: {
    ssr: resolve(root, 'tests/bench/loadBench.ts'),
    outDir,
    emptyOutDir: true,
    target: 'node20',
    rollupOptions: { output: { entryFileNames: 'loadBench.mjs' } },
  },
  ssr: { noExternal: true },
});
const bundle = resolve(outDir, 'loadBench.mjs');

const modelsDir = resolve(root, process.env.MODELS_DIR ?? '../shared/models');
const models = existsSync(modelsDir)
  ? readdirSync(modelsDir)
      .filter((f) => /\.(obj|ply|stl|gltf|glb)$/i.test(f))
      .map((f) => resolve(modelsDir, f))
  : [];
if (models.length === 0) console.log(`no scanned models in ${modelsDir} (set MODELS_DIR); only the generated mesh is measured`);
const cases = [...models, 'generated'];

function run(kind, spec) {
  try {
    return JSON.parse(
      execFileSync(process.execPath, ['--max-old-space-size=8192', bundle, kind, spec], { encoding: 'utf8', maxBuffer: 1 << 20 })
        .trim()
        .split('\n')
        .pop(),
    );
  } catch (error) {
    return { case: kind, name: spec, error: String(error.stdout || error.message).trim() };
  }
}

const f = (n, digits = 0) => n.toFixed(digits).padStart(8);
console.log('\nparse + prepare (weld, normals, smoothed normals sigma 2), one fresh process per model');
console.log('model                      file MB  in tris    verts     tris  parse ms prepare ms  peak RSS MB  above start MB');
for (const spec of cases) {
  const r = run('load', spec);
  if (r.error) {
    console.log(`${r.name}: ${r.error}`);
    continue;
  }
  console.log(
    `${r.name.padEnd(24)} ${f(r.megabytes, 1)} ${String(r.inputTriangles).padStart(8)} ${String(r.vertices).padStart(8)} ${String(r.triangles).padStart(8)} ${f(r.parseMs)} ${f(r.prepareMs, 0).padStart(10)} ${f(r.peakRssMB).padStart(12)} ${f(r.peakAboveBaselineMB).padStart(15)}`,
  );
}
console.log(
  '\nweld + vertex normals from a triangle soup: ours (weldVertices + angle-weighted normals) vs three (mergeVertices + computeVertexNormals), median of 3, alternating',
);
console.log('model                    soup tris   ours ms  three ms  ours/three  verts ours  verts three');
for (const spec of cases) {
  const r = run('ratio', spec);
  if (r.error) {
    console.log(`${r.name}: ${r.error}`);
    continue;
  }
  console.log(
    `${r.name.padEnd(24)} ${String(r.soupTriangles).padStart(9)} ${f(r.oursMs)}  ${f(r.threeMs)}  ${f(r.ratio, 2).padStart(10)}  ${String(r.oursVertices).padStart(10)}  ${String(r.threeVertices).padStart(11)}`,
  );
}
