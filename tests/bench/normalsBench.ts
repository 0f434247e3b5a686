/**
 * Smoothed-normal throughput for `npm run bench` (bundled by Vite, run in its own Node
 * process by scripts/bench.mjs): on a generated torus, welded once, times
 *   - three.js BufferGeometry.computeVertexNormals (index + positions of the welded mesh),
 *   - computeSmoothedNormals at sigma = 0 (the one-ring normal),
 *   - computeSmoothedNormals at sigma = 2 from scratch (adjacency + one-ring + diffusion),
 *   - recomputeSmoothedNormals at sigma = 2 with the adjacency cached (dragging sigma),
 * alternating, in a rotating order, after one untimed warm-up of each. Prints one JSON line.
 * argv: majorSegments minorSegments repetitions (triangles = 2 x major x minor).
 */
import { BufferAttribute, BufferGeometry } from 'three';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import { prepareMesh, recomputeSmoothedNormals, smoothingWidths } from '../../src/geometry/prepareMesh.ts';

const [major, minor, repetitions] = process.argv.slice(2).map(Number);
const torus = createTorus(1, 0.4, major, minor);
const mesh = weldVertices(torus.positions, torus.indices);
const triangles = mesh.indices.length / 3;
const prepared = prepareMesh(mesh.positions, mesh.indices, { sigma: 0, detailSigma: 0 }); // for the cached-adjacency case

const geometry = new BufferGeometry();
geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
geometry.setIndex(new BufferAttribute(mesh.indices, 1));

const cases: Record<string, () => unknown> = {
  three: () => {
    geometry.deleteAttribute('normal');
    geometry.computeVertexNormals();
    return geometry.getAttribute('normal');
  },
  sigma0: () => computeSmoothedNormals(mesh, { sigma: 0, detailSigma: 0 }),
  sigma2: () => computeSmoothedNormals(mesh, smoothingWidths({ sigma: 2, detailSigma: 0 }, prepared.radius)),
  sigma2Cached: () => recomputeSmoothedNormals(prepared, { sigma: 2, detailSigma: 0 }),
};
const names = Object.keys(cases);
const samples: Record<string, number[]> = Object.fromEntries(names.map((n) => [n, []]));
for (const name of names) cases[name](); // warm-up (JIT), not counted
for (let rep = 0; rep < repetitions; rep++) {
  for (let k = 0; k < names.length; k++) {
    const name = names[(k + rep) % names.length];
    const start = performance.now();
    cases[name]();
    samples[name].push(performance.now() - start);
  }
}
const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const medians = Object.fromEntries(names.map((n) => [n, median(samples[n])]));
console.log(
  JSON.stringify({
    triangles,
    vertices: mesh.positions.length / 3,
    repetitions,
    medianMs: medians,
    samplesMs: samples,
    node: process.version,
  }),
);
