/**
 * n_s at the widths the user picks, for `npm run bench` (issue 24, point 2; bundled by Vite
 * and run in its own Node process by scripts/bench.mjs): on the big-mesh bench's torus
 * (R = 1, r = 0.6, about 2 segments² triangles), times from the welded mesh
 *   - defaultSigma: operator (prepareMesh's smoothingOperator: from the triangles on the
 *     two-level path, else with the adjacency), one-ring normals and n_s at the default
 *     sigma, the Worker's smoothing of a new big model (its two-level path loaded, as there);
 *   - largestSigma: the same at the slider's largest sigma;
 *   - degrees: the Chebyshev degree of each on the mesh, and the path each took.
 * Prints one JSON line. argv: segments repetitions.
 */
import { TEST_SURFACES } from '../../src/models/curvatureTestSurfaces.ts';
import { computeOneRingNormals } from '../../src/geometry/vertexNormals.ts';
import { computeSmoothedNormals } from '../../src/geometry/smoothedNormals.ts';
import { loadTwoLevelPath, surfaceGaussianDegree, takesTwoLevel } from '../../src/geometry/surfaceGaussian.ts';
import { smoothingOperator, smoothingWidths } from '../../src/geometry/prepareMesh.ts';
import { modelRadius, meanEdgeLength } from '../../src/geometry/meshMetrics.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { SETTINGS_SCHEMA } from '../../src/settings/Settings.ts';

const [segments, repetitions] = process.argv.slice(2).map(Number);
const mesh = TEST_SURFACES.torus.build(2 * segments * segments);
const radius = modelRadius(mesh.positions);
const spec = SETTINGS_SCHEMA.sigma;
const largest = spec.kind === 'number' ? spec.max : NaN;
const widths = { defaultSigma: DEFAULT_SETTINGS.sigma, largestSigma: largest };

await loadTwoLevelPath();
const paths: Record<string, string> = {};

function smooth(name: string, percent: number): number {
  const setting = { sigma: percent, detailSigma: DEFAULT_SETTINGS.detailSigma };
  const operator = smoothingOperator(mesh, setting);
  const sigma = (percent / 100) * radius;
  paths[name] = takesTwoLevel(operator, sigma) ? 'two-level' : 'series';
  const oneRingNormals = computeOneRingNormals(mesh);
  computeSmoothedNormals(mesh, smoothingWidths(setting, radius), {
    operator,
    oneRingNormals,
    consumeOneRingNormals: { fallbackNormals: oneRingNormals },
  });
  return surfaceGaussianDegree(operator, sigma);
}

const samples: Record<string, number[]> = { defaultSigma: [], largestSigma: [] };
const degrees: Record<string, number> = {};
for (let rep = 0; rep < repetitions; rep++) {
  for (const name of rep % 2 === 0 ? ['defaultSigma', 'largestSigma'] : ['largestSigma', 'defaultSigma']) {
    const start = performance.now();
    degrees[name] = smooth(name, widths[name as keyof typeof widths]);
    samples[name].push(performance.now() - start);
  }
}
const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
console.log(
  JSON.stringify({
    triangles: mesh.indices.length / 3,
    vertices: mesh.positions.length / 3,
    sigmaPerEdgeLength: Object.fromEntries(Object.entries(widths).map(([k, p]) => [k, ((p / 100) * radius) / meanEdgeLength(mesh)])),
    widths,
    degrees,
    paths,
    repetitions,
    medianMs: Object.fromEntries(Object.keys(samples).map((n) => [n, median(samples[n])])),
    samplesMs: samples,
  }),
);
