/**
 * One benchmark case, run in its own Node process by scripts/bench-load.mjs (bundled by
 * Vite first): parse a model file with our loaders, prepare it (weld, normals, smoothed
 * normals), and report times and the process's peak memory. The `ratio` case times our
 * weld + shading normals against three's mergeVertices + computeVertexNormals on the same
 * triangle soup, alternating, in one process.
 */
import { readFileSync } from 'node:fs';
import { BufferGeometry, Float32BufferAttribute } from 'three';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import { parseModel } from '../../src/loaders/parseModel.ts';
import { prepareMesh } from '../../src/geometry/prepareMesh.ts';
import { weldVertices } from '../../src/geometry/weldVertices.ts';
import { computeShadingNormals } from '../../src/geometry/vertexNormals.ts';
import { createTorus } from '../../src/models/analyticSurfaces.ts';
import { writeStlBinary } from '../e2e/support/badInputCorpus.ts';

const MB = 1024 * 1024;

/** 2 x 1000 x 500 = 1,000,000 triangles, as a binary STL (a soup, as scanners write it). */
function generatedFile(): { name: string; bytes: Uint8Array } {
  return { name: 'torus-1M.stl', bytes: writeStlBinary(createTorus(1, 0.4, 1000, 500)) };
}

function fileFor(spec: string): { name: string; bytes: Uint8Array } {
  return spec === 'generated' ? generatedFile() : { name: spec.split('/').pop()!, bytes: new Uint8Array(readFileSync(spec)) };
}

async function load(spec: string): Promise<void> {
  const file = fileFor(spec);
  const baselineRss = process.memoryUsage().rss;
  const buffer = file.bytes.slice().buffer as ArrayBuffer;
  const t0 = performance.now();
  const parsed = await parseModel(buffer, file.name);
  const t1 = performance.now();
  const prepared = prepareMesh(parsed.positions, parsed.indices, { sigma: 2, detailSigma: 0 });
  const t2 = performance.now();
  const peakRss = process.resourceUsage().maxRSS * 1024;
  console.log(
    JSON.stringify({
      case: 'load',
      name: file.name,
      megabytes: file.bytes.length / MB,
      inputTriangles: parsed.triangleCount,
      vertices: prepared.vertexCount,
      triangles: prepared.triangleCount,
      parseMs: t1 - t0,
      prepareMs: t2 - t1,
      peakRssMB: peakRss / MB,
      peakAboveBaselineMB: (peakRss - baselineRss) / MB,
    }),
  );
}

function soupOf(positions: Float32Array, indices: Uint32Array | null): Float32Array {
  if (!indices) return positions;
  const soup = new Float32Array(indices.length * 3);
  for (let i = 0; i < indices.length; i++) soup.set(positions.subarray(3 * indices[i], 3 * indices[i] + 3), 3 * i);
  return soup;
}

async function ratio(spec: string): Promise<void> {
  const file = fileFor(spec);
  const parsed = await parseModel(file.bytes.slice().buffer as ArrayBuffer, file.name);
  const soup = soupOf(parsed.positions, parsed.indices);
  const ours: number[] = [];
  const three: number[] = [];
  let oursVertices = 0;
  let threeVertices = 0;
  for (let repeat = 0; repeat < 3; repeat++) {
    let t = performance.now();
    const welded = weldVertices(soup, null);
    computeShadingNormals(welded);
    ours.push(performance.now() - t);
    oursVertices = welded.positions.length / 3;

    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(soup, 3));
    t = performance.now();
    const merged = mergeVertices(geometry);
    merged.computeVertexNormals();
    three.push(performance.now() - t);
    threeVertices = merged.getAttribute('position').count;
  }
  const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  console.log(
    JSON.stringify({
      case: 'ratio',
      name: file.name,
      soupTriangles: soup.length / 9,
      oursMs: median(ours),
      threeMs: median(three),
      ratio: median(ours) / median(three),
      oursVertices,
      threeVertices,
    }),
  );
}

const [kind, spec] = process.argv.slice(2);
(kind === 'ratio' ? ratio(spec) : load(spec)).catch((error: unknown) => {
  console.log(JSON.stringify({ case: kind, name: spec, error: error instanceof Error ? error.message : String(error) }));
  process.exitCode = 1;
});
