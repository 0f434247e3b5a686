/**
 * The whole mesh pipeline the app runs (in a Worker) on a newly loaded model:
 * weld → split creases → shading normals n → smoothed normals n_s → metrics. Positions are not recentred:
 * the app frames the model with `center` and `radius`.
 *
 * The surface Gaussian's operator (which walks the mesh's index), the one-ring normals and n
 * are cached per prepared mesh (keyed on its index array) so that recomputeSmoothedNormals,
 * called while the user drags sigma, only redoes the smoothing. A PreparedMesh that crossed a
 * Worker boundary is a copy without a cache entry; the first recompute then rebuilds them.
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { weldVertices } from './weldVertices.ts';
import { computeOneRingNormals, computeShadingNormals } from './vertexNormals.ts';
import { buildVertexAdjacency, type VertexAdjacency } from './vertexAdjacency.ts';
import { computeDetailNormals, computeSmoothedNormals, type SmoothingWidths } from './smoothedNormals.ts';
import {
  cornerOperator,
  releaseSurfaceGaussianOperator,
  surfaceGaussianOperator,
  takesTwoLevel,
  type SurfaceGaussianOperator,
} from './surfaceGaussian.ts';
import { meanEdgeLength, modelCenter, modelRadius } from './meshMetrics.ts';
import { splitCreases } from './splitCreases.ts';
import { chooseCreaseAngle, type CreaseSetting } from './creaseChoice.ts';
import { releaseBuffers } from './releaseBuffers.ts';
import { faceCross } from './faceCross.ts';

/** What prepareMesh does without a crease setting: no splitting (the mesh as welded). */
export const NO_CREASES: CreaseSetting = { mode: 'off', angleDegrees: 0 };

export interface PreparedMesh {
  positions: Float32Array;
  indices: Uint32Array;
  shadingNormals: Float32Array;
  smoothedNormals: Float32Array;
  center: [number, number, number];
  radius: number;
  meanEdgeLength: number;
  vertexCount: number;
  triangleCount: number;
  /** The crease angle the mesh was split at (degrees), 0 when it was not split. */
  creaseAngle: number;
  /** Edges sharper than creaseAngle, whose vertices were split. */
  creaseEdgeCount: number;
}

/** A prepared mesh before its smoothed normals: enough for a plain frame. */
export type UnsmoothedMesh = Omit<PreparedMesh, 'smoothedNormals'>;

/**
 * The smoothing widths as the settings give them: per cent of the model radius, so that the
 * enhancement is a property of the shape, not of its triangulation (issue 24).
 */
export interface SmoothingSetting {
  sigma: number;
  detailSigma: number;
}

/** The widths in model units, for a mesh of this radius. */
export function smoothingWidths(setting: SmoothingSetting, radius: number): SmoothingWidths {
  return { sigma: (setting.sigma / 100) * radius, detailSigma: (setting.detailSigma / 100) * radius };
}

interface SmoothingInputs {
  /** The mesh's positions when these were made (compared by identity). */
  positions: Float32Array;
  operator: SurfaceGaussianOperator;
  oneRingNormals: Float32Array;
  /** n, for the detail floor. */
  shadingNormals: Float32Array;
}

// Shares of the overall progress bar, roughly proportional to run time. The smoothing
// share is interpolated so that its last report equals SMOOTHING_END exactly.
const SMOOTHING_START = 0.55;
const SMOOTHING_END = 0.95;

const smoothingCache = new WeakMap<Uint32Array, SmoothingInputs>();

/**
 * @param indices triangle index triples, or null for a non-indexed triangle soup.
 * @param smoothing the widths of the normal smoothing, in per cent of the model radius.
 * @param onProgress fraction in [0, 1] of the whole pipeline, and the current stage name.
 * @param creases which edges are hard (creaseChoice.ts); their vertices are split after
 *   welding, so that neither n nor n_s is averaged across them.
 * @param onUnsmoothed called before the smoothing with everything else, so that a plain
 *   frame can be drawn while n_s is computed. It may take (transfer) the mesh's arrays when
 *   the mesh keeps its smoothing inputs (below keepSmoothingInputsBelow): the smoothing then
 *   walks the kept copy of the index. A bigger mesh's smoothing reads the mesh's own.
 * @param releaseInput the caller gives `positions` and `indices` up: those the welded mesh
 *   does not reuse are freed right after welding (a soup's are 3x the welded mesh).
 * @param keepSmoothingInputsBelow a mesh of this many triangles or more keeps no adjacency
 *   and one-ring normals for a later sigma: its diffusion overwrites the one-ring normals and
 *   the adjacency is freed at once (16 MB on 2M triangles, issue 14). A recompute rebuilds them.
 */
export function prepareMesh(
  positions: Float32Array,
  indices: Uint32Array | null,
  smoothing: SmoothingSetting,
  onProgress?: (fraction: number, stage: string) => void,
  creases: CreaseSetting = NO_CREASES,
  onUnsmoothed?: (mesh: UnsmoothedMesh) => void,
  releaseInput = false,
  keepSmoothingInputsBelow = Infinity,
): PreparedMesh {
  if (positions.length === 0) throw new Error('prepareMesh: the mesh has no vertices');
  if (indices !== null && indices.length === 0) throw new Error('prepareMesh: the mesh has no triangles');
  if (indices === null && positions.length < 9) throw new Error('prepareMesh: the mesh has no triangles');

  onProgress?.(0, 'welding');
  const welded: IndexedMesh = weldVertices(positions, indices);
  if (releaseInput) {
    if (positions !== welded.positions) releaseBuffers(positions);
    if (indices !== null && indices !== welded.indices) releaseBuffers(indices);
  }
  const triangleCount = welded.indices.length / 3;
  if (triangleCount === 0) {
    throw new Error('prepareMesh: no triangles left after welding (all were degenerate)');
  }

  if (!hasNonZeroArea(welded)) {
    throw new Error('prepareMesh: every triangle has zero area (collinear corners): there is no surface to shade');
  }

  onProgress?.(0.15, 'creases');
  const creaseAngle = chooseCreaseAngle(welded, creases).angleDegrees;
  const split = splitCreases(welded, creaseAngle);
  const mesh = split.mesh; // welded, with vertices along creases split

  onProgress?.(0.25, 'shading normals');
  const shadingNormals = computeShadingNormals(mesh);
  const keepSmoothingInputs = triangleCount < keepSmoothingInputsBelow;
  // A mesh that keeps its smoothing inputs builds its adjacency after onUnsmoothed (the plain
  // frame does not wait for it), on a copy of the index: the Worker gives the mesh's away.
  // A bigger one builds it first, and its normals' float64 sums (24 MB on 1M vertices) and
  // the adjacency's temporaries never coexist.
  let adjacency: VertexAdjacency | null = null;
  let bigMeshOperator: SurfaceGaussianOperator | null = null;
  if (!keepSmoothingInputs) {
    onProgress?.(0.4, 'adjacency');
    bigMeshOperator = smoothingOperator(mesh, smoothing);
  }
  const oneRingNormals = computeOneRingNormals(mesh);
  // what the smoothing reads after the Worker gave the mesh's arrays away (a small mesh's)
  const kept = keepSmoothingInputs
    ? { indices: mesh.indices.slice(), positions: mesh.positions.slice(), shadingNormals: shadingNormals.slice() }
    : null;
  const unsmoothed: UnsmoothedMesh = {
    positions: mesh.positions,
    indices: mesh.indices,
    shadingNormals,
    center: modelCenter(mesh.positions),
    radius: modelRadius(mesh.positions),
    meanEdgeLength: meanEdgeLength(welded), // the split copies along creases would count those edges twice
    vertexCount: mesh.positions.length / 3,
    triangleCount,
    creaseAngle,
    creaseEdgeCount: split.creaseEdgeCount,
  };
  onUnsmoothed?.(unsmoothed);
  if (kept) {
    onProgress?.(0.4, 'adjacency');
    adjacency = buildVertexAdjacency({ positions: kept.positions, indices: kept.indices }, unsmoothed.vertexCount);
  }
  // the operator holds the positions: its two-level path (a wide sigma) reads them
  const operator = bigMeshOperator ?? surfaceGaussianOperator(kept!.positions, adjacency!);
  if (kept) {
    smoothingCache.set(mesh.indices, { positions: mesh.positions, operator, oneRingNormals, shadingNormals: kept.shadingNormals });
  }

  onProgress?.(SMOOTHING_START, 'smoothed normals');
  let detailNormals: Float32Array | null = null;
  const smoothedNormals = computeSmoothedNormals(mesh, smoothingWidths(smoothing, unsmoothed.radius), {
    operator,
    oneRingNormals,
    shadingNormals: kept ? kept.shadingNormals : shadingNormals,
    onProgress: (fraction) => onProgress?.(SMOOTHING_START * (1 - fraction) + SMOOTHING_END * fraction, 'smoothed normals'),
    ...(keepSmoothingInputs ? {} : { consumeOneRingNormals: { fallbackNormals: shadingNormals }, operatorNotKept: true }),
    onDetailNormals: (normals) => (detailNormals = normals),
  });
  // its indices are the mesh's
  if (!keepSmoothingInputs) releaseSurfaceGaussianOperator(operator);

  const prepared: PreparedMesh = { ...unsmoothed, smoothedNormals };
  if (detailNormals) keepDetailNormals(prepared, smoothing.detailSigma, detailNormals);
  onProgress?.(1, 'done');
  return prepared;
}

/**
 * The operator of a mesh's first smoothing, built the cheaper way: from its triangles alone
 * when that smoothing takes the two-level path, which needs no adjacency (0.5 s on 2M
 * triangles); else from its adjacency. The detail floor's short series then runs on the
 * triangles' operator too: the same one-ring walk away from borders, which the adjacency
 * corrects (surfaceGaussian.ts).
 */
export function smoothingOperator(mesh: IndexedMesh, smoothing: SmoothingSetting): SurfaceGaussianOperator {
  const { sigma } = smoothingWidths(smoothing, modelRadius(mesh.positions));
  const fromTriangles = cornerOperator(mesh.positions, mesh.indices, mesh.positions.length / 3);
  if (takesTwoLevel(fromTriangles, sigma)) return fromTriangles;
  releaseSurfaceGaussianOperator(fromTriangles);
  return surfaceGaussianOperator(mesh.positions, buildVertexAdjacency(mesh));
}

/** True when at least one triangle has a non-zero (finite) cross product of its edges. */
function hasNonZeroArea(mesh: IndexedMesh): boolean {
  const cross = new Float64Array(3);
  for (let t = 0; t < mesh.indices.length / 3; t++) if (faceCross(mesh, t, cross) > 0) return true;
  return false;
}

/** Whether a new sigma can be smoothed without the mesh's arrays (its adjacency and one-ring normals are kept). */
export function holdsSmoothingInputs(prepared: PreparedMesh): boolean {
  return (smoothingCache.get(prepared.indices)?.operator.adjacency.indices.length ?? 0) > 0; // a detached index reads as empty
}

/** False once the mesh's arrays were transferred away (a detached array reads as empty). */
export function holdsMeshArrays(prepared: PreparedMesh): boolean {
  return prepared.indices.length > 0 && prepared.positions.length > 0 && prepared.shadingNormals.length > 0;
}

/**
 * Puts copies of the arrays back into a prepared mesh whose own were transferred away. The
 * object stays the same, so whatever is cached on it stays; so does its smoothing cache.
 */
export function restoreMeshArrays(prepared: PreparedMesh, arrays: Pick<PreparedMesh, 'positions' | 'indices' | 'shadingNormals'>): void {
  if (arrays.positions.length !== prepared.vertexCount * 3 || arrays.indices.length !== prepared.triangleCount * 3)
    throw new Error('the arrays brought back belong to another mesh');
  const cached = smoothingCache.get(prepared.indices);
  prepared.positions = arrays.positions;
  prepared.indices = arrays.indices;
  prepared.shadingNormals = arrays.shadingNormals;
  if (cached) {
    // an adjacency rebuilt from the given-away arrays walked their index: now the copy's
    const { adjacency } = cached.operator;
    const held = cached.operator.positions?.length ? cached.operator.positions : prepared.positions;
    const operator =
      adjacency.indices.length > 0
        ? { ...cached.operator, positions: held }
        : { ...cached.operator, adjacency: { ...adjacency, indices: prepared.indices }, positions: held };
    const shadingNormals = cached.shadingNormals.length > 0 ? cached.shadingNormals : prepared.shadingNormals;
    smoothingCache.set(prepared.indices, { ...cached, positions: prepared.positions, operator, shadingNormals });
  }
}

/** The cached smoothing inputs of a prepared mesh, rebuilt from its arrays when missing. */
function smoothingInputs(prepared: PreparedMesh): SmoothingInputs {
  let inputs = smoothingCache.get(prepared.indices);
  if (inputs === undefined || inputs.positions !== prepared.positions || inputs.operator.adjacency.indices.length === 0) {
    const mesh: IndexedMesh = { positions: prepared.positions, indices: prepared.indices };
    inputs = {
      positions: prepared.positions,
      operator: surfaceGaussianOperator(prepared.positions, buildVertexAdjacency(mesh)),
      oneRingNormals: computeOneRingNormals(mesh),
      shadingNormals: prepared.shadingNormals,
    };
    smoothingCache.set(prepared.indices, inputs);
  }
  return inputs;
}

/**
 * n_d of the mesh's last detail floor (per cent of the radius): a new sigma keeps the floor, so
 * dragging sigma smooths n_d once. Kept on a mesh that keeps its smoothing inputs; a big
 * mesh's (made by its first smoothing) is handed over once.
 */
const detailNormalsKept = new WeakMap<PreparedMesh, { detailSigma: number; normals: Float32Array; once: boolean }>();

/** n_d = normalize(G_sigma0 * n) for a detail floor (per cent of the model radius), kept or made. */
export function detailNormalsOf(prepared: PreparedMesh, detailSigma: number): Float32Array {
  const kept = detailNormalsKept.get(prepared);
  if (kept?.once) {
    detailNormalsKept.delete(prepared);
    handedOnce.add(kept.normals);
  }
  if (kept && kept.detailSigma === detailSigma) return kept.normals;
  const { operator, shadingNormals } = smoothingInputs(prepared);
  const normals = computeDetailNormals(shadingNormals, operator, (detailSigma / 100) * prepared.radius);
  keepDetailNormals(prepared, detailSigma, normals);
  return normals;
}

/** Frees the fields among `fields` that are n_d arrays this mesh no longer keeps (a big mesh's, handed over once). */
export function releaseUnkeptDetailNormals(prepared: PreparedMesh, fields: readonly Float32Array[]): void {
  const kept = detailNormalsKept.get(prepared)?.normals;
  for (const field of fields) if (field !== kept && handedOnce.has(field)) releaseBuffers(field);
}

// n_d arrays that were kept once: nothing holds them after their one read
const handedOnce = new WeakSet<Float32Array>();

function keepDetailNormals(prepared: PreparedMesh, detailSigma: number, normals: Float32Array): void {
  detailNormalsKept.set(prepared, { detailSigma, normals, once: !smoothingCache.has(prepared.indices) });
}

/** New smoothed normals for other widths, reusing the welded mesh (and cached operator, and n_d of the same floor). */
export function recomputeSmoothedNormals(prepared: PreparedMesh, smoothing: SmoothingSetting): Float32Array {
  const { operator, oneRingNormals, shadingNormals } = smoothingInputs(prepared);
  const kept = detailNormalsKept.get(prepared);
  return computeSmoothedNormals(prepared, smoothingWidths(smoothing, prepared.radius), {
    operator,
    oneRingNormals,
    shadingNormals,
    ...(kept && kept.detailSigma === smoothing.detailSigma ? { detailNormals: kept.normals } : {}),
    onDetailNormals: (normals) => keepDetailNormals(prepared, smoothing.detailSigma, normals),
  });
}

/**
 * Exaggerated shading's normals at `sigmas` (per cent of the model radius;
 * computeMultiScaleNormals), reusing the cached operator. Its code loads on first use: the
 * default scene has none (issue 14).
 */
export async function recomputeMultiScaleNormals(prepared: PreparedMesh, sigmas: readonly number[]): Promise<Float32Array> {
  const { computeMultiScaleNormals } = await import('./multiScaleNormals.ts');
  const { operator, oneRingNormals } = smoothingInputs(prepared);
  const lengths = sigmas.map((sigma) => (sigma / 100) * prepared.radius);
  return computeMultiScaleNormals(prepared, lengths, { operator, oneRingNormals });
}
