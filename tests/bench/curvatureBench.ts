/**
 * Per-vertex curvature precompute for `npm run bench` (bundled by Vite, run in its own Node
 * process by scripts/bench.mjs; issue 11, point 6). On one mesh, prepared as the app's
 * Worker prepares it (weld, n, n_s at sigma 2), times, interleaved in a rotating order after
 * one untimed warm-up of each:
 *   - peer: the algorithm of three.js's webgl_materials_curvature example on the mesh's
 *     non-indexed soup (tests/bench/peerCurvature.ts), neighbour dictionary included;
 *   - meanCurvatures: computeMeanCurvatures(mesh, [n, n_s]), what the default pays at load;
 *   - operatorAtLoad: the same through a MeanCurvatureOperator built at load and kept;
 *   - vertexCurvature / vertexCurvatureBefore: computeVertexCurvature(mesh, n) now, and the
 *     implementation it replaced (tests/unit/referenceVertexCurvature.ts), one field each;
 *   - weldSoup: weldVertices of the soup, for scale (the app pays it for every model anyway);
 *   - sigma1 / sigma2 / sigma4: one sigma change as the Worker makes it: recomputeSmoothedNormals
 *     (adjacency cached; the two-level path loaded, as the Worker loads it for 100k vertices or
 *     more), then K(n_s) from the MeanCurvatureOperator kept since load (the Worker keeps
 *     one below 500k faces); the parts are timed separately as well, and K(n_s) also by
 *     computeMeanCurvatures, which a mesh above 500k faces pays instead;
 *   - sigmaDefault: a sigma change to the default sigma with the default detail floor kept
 *     (its n_d made once, as the Worker keeps it), then the pair K(n_d), K(n_s) of n' from the
 *     kept operator, as the Worker replies it (sharpeningCurvatures.ts).
 * Prints one JSON line.
 * argv: objPath ('' for the generated torus) repetitions
 */
import { readFileSync } from 'node:fs';
import { parseObj } from '../../src/loaders/parseObj.ts';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { detailNormalsOf, prepareMesh, recomputeSmoothedNormals } from '../../src/geometry/prepareMesh.ts';
import { combinedField, curvaturePairs, smoothedNormalsOfBand } from '../../src/geometry/sharpeningCurvatures.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { loadTwoLevelPath, mayTakeTwoLevel } from '../../src/geometry/surfaceGaussian.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { applyMeanCurvatureOperator, computeMeanCurvatures, meanCurvatureOperator } from '../../src/geometry/meanCurvature.ts';
import { computeVertexCurvature } from '../../src/geometry/vertexCurvature.ts';
import { referenceVertexCurvature } from '../unit/referenceVertexCurvature.ts';
import { peerCurvature } from './peerCurvature.ts';

const [objPath, repetitionsText] = process.argv.slice(2);
const repetitions = Number(repetitionsText);
const SIGMAS = [1, 2, 4];
const LOAD_SIGMA = 2;

const raw = objPath ? parseObj(readFileSync(objPath, 'utf8')) : createTorus(1, 0.4, 250, 200);
if (mayTakeTwoLevel(raw.positions.length / 3)) await loadTwoLevelPath();
const prepared = prepareMesh(raw.positions, raw.indices, { sigma: LOAD_SIGMA, detailSigma: 0 });
const { shadingNormals, smoothedNormals, indices } = prepared;

// the prepared mesh as the soup the peer works on: every triangle its own three corners
const soupPositions = new Float32Array(indices.length * 3);
const soupNormals = new Float32Array(indices.length * 3);
for (let corner = 0; corner < indices.length; corner++) {
  const v = 3 * indices[corner];
  for (let k = 0; k < 3; k++) {
    soupPositions[3 * corner + k] = prepared.positions[v + k];
    soupNormals[3 * corner + k] = shadingNormals[v + k];
  }
}

const operator = meanCurvatureOperator(prepared);
const parts: Record<string, number[]> = Object.fromEntries(
  SIGMAS.flatMap((s) => [
    [`smoothing${s}`, []],
    [`curvature${s}`, []],
    [`keptOperator${s}`, []],
  ]),
);
let record = false;

/** A case: does its work once and returns the milliseconds it took. */
const timed = (work: () => unknown) => () => {
  const start = performance.now();
  work();
  return performance.now() - start;
};
/** One sigma change: smoothing + K(n_s) from the kept operator is the case's time; computeMeanCurvatures is extra. */
const sigmaChange = (sigma: number) => () => {
  const start = performance.now();
  const normals = recomputeSmoothedNormals(prepared, { sigma: sigma, detailSigma: 0 });
  const middle = performance.now();
  applyMeanCurvatureOperator(operator, prepared, normals);
  const end = performance.now();
  computeMeanCurvatures(prepared, [normals]);
  if (record) {
    parts[`smoothing${sigma}`].push(middle - start);
    parts[`keptOperator${sigma}`].push(end - middle);
    parts[`curvature${sigma}`].push(performance.now() - end);
  }
  return end - start;
};

/** A sigma change at the default widths, its floor kept: n_s, then the pair of n' (two fields). */
const defaultSigmaChange = () => {
  const start = performance.now();
  const { sigma, detailSigma } = DEFAULT_SETTINGS;
  const normals = recomputeSmoothedNormals(prepared, { sigma, detailSigma });
  const detail = detailNormalsOf(prepared, detailSigma);
  // as the Worker does on a mesh with a kept operator: the combination m - n + n_d as one array
  const fields =
    detailSigma > 0 ? [detail, combinedField(smoothedNormalsOfBand(normals, shadingNormals, detail))] : [shadingNormals, normals];
  curvaturePairs(...(fields.map((field) => applyMeanCurvatureOperator(operator, prepared, field)) as [Float32Array, Float32Array]));
  return performance.now() - start;
};

const cases: Record<string, () => number> = {
  peer: timed(() => peerCurvature(soupPositions, soupNormals)),
  meanCurvatures: timed(() => computeMeanCurvatures(prepared, [shadingNormals, smoothedNormals])),
  operatorAtLoad: timed(() => {
    const kept = meanCurvatureOperator(prepared);
    return [applyMeanCurvatureOperator(kept, prepared, shadingNormals), applyMeanCurvatureOperator(kept, prepared, smoothedNormals)];
  }),
  vertexCurvature: timed(() => computeVertexCurvature(prepared, shadingNormals)),
  vertexCurvatureBefore: timed(() => referenceVertexCurvature(prepared, shadingNormals)),
  weldSoup: timed(() => weldVertices(soupPositions, null)),
  ...Object.fromEntries(SIGMAS.map((s) => [`sigma${s}`, sigmaChange(s)])),
  sigmaDefault: defaultSigmaChange,
};
const names = Object.keys(cases);
const samples: Record<string, number[]> = Object.fromEntries(names.map((n) => [n, []]));
for (const name of names) cases[name](); // warm-up (JIT), not counted
record = true;
for (let rep = 0; rep < repetitions; rep++) {
  for (let k = 0; k < names.length; k++) {
    const name = names[(k + rep) % names.length];
    samples[name].push(cases[name]());
  }
}
const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const medianMs = Object.fromEntries([...names, ...Object.keys(parts)].map((n) => [n, median(samples[n] ?? parts[n])]));
// ratios paired within each repetition (same moment, so drift cancels), then the median
const pairedRatio = (slow: string, fast: string) => median(samples[slow].map((t, i) => t / samples[fast][i]));
console.log(
  JSON.stringify({
    model: objPath || 'generated torus 250 x 200',
    vertices: prepared.vertexCount,
    triangles: prepared.triangleCount,
    loadSigma: LOAD_SIGMA,
    sigmas: SIGMAS,
    defaultWidths: { sigma: DEFAULT_SETTINGS.sigma, detailSigma: DEFAULT_SETTINGS.detailSigma },
    repetitions,
    medianMs,
    peerToMeanCurvatures: pairedRatio('peer', 'meanCurvatures'),
    beforeToVertexCurvature: pairedRatio('vertexCurvatureBefore', 'vertexCurvature'),
    samplesMs: { ...samples, ...parts },
    node: process.version,
  }),
);
