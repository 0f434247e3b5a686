/**
 * The geometry Worker: welding, normals and smoothed normals off the main thread. It keeps
 * the last prepared mesh so that a new sigma only recomputes the smoothed normals. Its
 * arrays go to the app without a copy (a 2M-triangle mesh is 46 MB, issue 14): what
 * re-smoothing reads stays here (not for a big mesh, whose first new sigma rebuilds it), and
 * a job that needs the arrays asks the app for copies.
 */
/// <reference lib="webworker" />
import {
  detailNormalsOf,
  holdsMeshArrays,
  holdsSmoothingInputs,
  prepareMesh,
  recomputeMultiScaleNormals,
  recomputeSmoothedNormals,
  releaseUnkeptDetailNormals,
  restoreMeshArrays,
  type PreparedMesh,
  type UnsmoothedMesh,
} from '../geometry/prepareMesh.ts';
import { builtinModel } from '../models/builtinModels.ts';
import { loadTwoLevelPath, mayTakeTwoLevel } from '../geometry/surfaceGaussian.ts';
import {
  applyMeanCurvatureOperator,
  computeMeanCurvatures,
  meanCurvatureOperator,
  type MeanCurvatureOperator,
  type NormalField,
} from '../geometry/meanCurvature.ts';
import { combinedField, curvaturePairs, smoothedNormalsOfBand } from '../geometry/sharpeningCurvatures.ts';
import { releaseBuffers } from '../geometry/releaseBuffers.ts';
import type { GeometryRequest, GeometryResponse, MeshReply } from './geometryProtocol.ts';

declare const self: DedicatedWorkerGlobalScope;

let current: PreparedMesh | null = null;
/** The prepare job whose 'unsmoothed' reply gave `current`'s arrays to the app. */
let currentJob = 0;

/** Copies asked of the app, by prepare job: settled when its 'mesh' reply comes. */
const awaitedMeshes = new Map<number, (reply: MeshReply) => void>();

/** The shown mesh with its arrays: the Worker's own, or copies asked of the app. */
async function shownMesh(jobId: number): Promise<PreparedMesh> {
  if (!current) throw new Error('no mesh prepared yet');
  const mesh = current;
  if (holdsMeshArrays(mesh)) return mesh;
  const meshJob = currentJob;
  const answer = await new Promise<MeshReply>((resolve) => {
    awaitedMeshes.set(meshJob, resolve);
    reply({ type: 'needMesh', jobId, meshJob });
  });
  if (!answer.mesh) throw new Error('the mesh is no longer shown');
  restoreMeshArrays(mesh, answer.mesh);
  return mesh;
}

/** The shown mesh, with what smoothing reads: its kept inputs, else its arrays (a big mesh keeps none). */
async function smoothableMesh(jobId: number): Promise<PreparedMesh> {
  if (!current) throw new Error('no mesh prepared yet');
  return holdsSmoothingInputs(current) ? current : shownMesh(jobId);
}

function reply(message: GeometryResponse, transfer: Transferable[] = []): void {
  self.postMessage(message, transfer);
}

// Requests are handled one at a time, in order, even where one awaits (the bunny's data).
let queue: Promise<void> = Promise.resolve();
self.onmessage = (event: MessageEvent<GeometryRequest | MeshReply>) => {
  const message = event.data;
  // a job waits for this one inside the queue: it cannot queue behind it
  if (message.type === 'mesh') {
    const resolve = awaitedMeshes.get(message.meshJob);
    awaitedMeshes.delete(message.meshJob);
    resolve?.(message);
  } else queue = queue.then(() => handle(message));
};

// The face geometry of the tensor fit, kept per mesh: a new sigma (or lambda, for
// vertex-exact) then costs one pass over the faces. It takes 72 bytes a face, so above
// KEPT_OPERATOR_FACES the geometry is recomputed instead of kept, and summed in float32
// (the pass's memory is part of a 2M-triangle load's peak).
const KEPT_OPERATOR_FACES = 500_000;
const curvatureOperators = new WeakMap<PreparedMesh, MeanCurvatureOperator>();
/** The mean curvature of each field: in one pass over the faces when the geometry is not kept. */
function meanCurvaturesOf(mesh: PreparedMesh, fields: NormalField[]): Float32Array[] {
  if (mesh.triangleCount > KEPT_OPERATOR_FACES) return computeMeanCurvatures(mesh, fields, 'float32');
  let operator = curvatureOperators.get(mesh);
  if (!operator) curvatureOperators.set(mesh, (operator = meanCurvatureOperator(mesh)));
  const kept = operator;
  return fields.map((field) => {
    if (!Array.isArray(field)) return applyMeanCurvatureOperator(kept, mesh, field as Float32Array);
    const combined = combinedField(field);
    const curvature = applyMeanCurvatureOperator(kept, mesh, combined);
    releaseBuffers(combined);
    return curvature;
  });
}

// The bend of the hard edges, which the split mesh's tensors cannot see; once per mesh.
const creaseCurvatures = new WeakMap<PreparedMesh, Float32Array | null>();
// Its code loads with the first mesh that has hard edges: the default scene has none.
async function creaseCurvatureOf(mesh: PreparedMesh): Promise<Float32Array | null> {
  if (mesh.creaseEdgeCount === 0) return null;
  if (!creaseCurvatures.has(mesh)) {
    const { creaseMeanCurvature } = await import('../geometry/creaseCurvature.ts');
    creaseCurvatures.set(mesh, creaseMeanCurvature(mesh));
  }
  return creaseCurvatures.get(mesh) ?? null;
}

/**
 * A curvature job: K of one normal field, or, `paired`, the pairs the vertex estimator's n'
 * reads (sharpeningCurvatures.ts): K(n), K(field) without a floor; K(n_d), K(n_s) with one.
 */
interface CurvatureJob {
  jobId: number;
  normals: Float32Array;
  paired?: { detailSigma: number };
}

/** K of each job on `mesh` (mean curvature x model radius, the creases' bend added), as 'vertexCurvature' replies in order. */
async function replyCurvatures(mesh: PreparedMesh, jobs: CurvatureJob[]): Promise<void> {
  if (jobs.length === 0) return;
  try {
    const start = performance.now();
    // each job's fields: one, or the two of its pair (all in one pass over the faces)
    const fields: NormalField[] = [];
    const detailFields: Float32Array[] = [];
    const firstField = jobs.map((job) => {
      const first = fields.length;
      const floor = job.paired?.detailSigma ?? 0;
      if (!job.paired) fields.push(job.normals);
      else if (floor === 0) fields.push(mesh.shadingNormals, job.normals);
      else {
        const detailNormals = detailNormalsOf(mesh, floor);
        fields.push(detailNormals, smoothedNormalsOfBand(job.normals, mesh.shadingNormals, detailNormals));
        detailFields.push(detailNormals);
      }
      return first;
    });
    const curvatures = meanCurvaturesOf(mesh, fields);
    // a big mesh's n_d is read once: freed now, not at a later collection (its peak)
    releaseUnkeptDetailNormals(mesh, detailFields);
    const creases = await creaseCurvatureOf(mesh);
    for (const curvature of curvatures)
      for (let i = 0; i < curvature.length; i++) curvature[i] = (curvature[i] + (creases ? creases[i] : 0)) * mesh.radius;
    const milliseconds = (performance.now() - start) / jobs.length;
    jobs.forEach(({ jobId, paired }, k) => {
      const first = firstField[k];
      const curvature = paired ? curvaturePairs(curvatures[first], curvatures[first + 1]) : curvatures[first];
      if (paired) releaseBuffers(curvatures[first], curvatures[first + 1]);
      reply({ type: 'vertexCurvature', jobId, curvature, milliseconds }, [curvature.buffer]);
    });
  } catch (error) {
    for (const { jobId } of jobs) reply({ type: 'error', jobId, message: error instanceof Error ? error.message : String(error) });
  }
}

async function handle(request: GeometryRequest): Promise<void> {
  const { jobId } = request;
  if (request.type === 'adopt') {
    current = request.geometry;
    currentJob = request.meshJob;
    return;
  }
  try {
    if (request.type === 'prepare') {
      const start = performance.now();
      const { source } = request;
      const raw =
        source.kind === 'builtin'
          ? await builtinModel(source.id, source.tessellation)
          : source.kind === 'shown'
            ? await shownMesh(jobId)
            : source;
      const jobs = request.curvatureJobs ?? {};
      const wantsCurvatures = jobs.shading !== undefined || jobs.smoothed !== undefined;
      // A big mesh stays here until its smoothing (which walks its index) and the curvatures
      // asked with it are done, and then goes over whole (no plain frame first), so that it is
      // never held twice. A smaller one goes over at once: as copies when the curvatures
      // computed after its smoothing need the arrays here, else as they are (its smoothing
      // walks the copy of the index kept with its smoothing inputs: prepareMesh).
      const bigMeshTriangles = request.bigMeshTriangles ?? Infinity;
      let heldBack: UnsmoothedMesh | null = null;
      const handOver = (geometry: UnsmoothedMesh) =>
        reply({ type: 'unsmoothed', jobId, geometry }, [
          geometry.positions.buffer,
          geometry.indices.buffer,
          geometry.shadingNormals.buffer,
        ]);
      // a big mesh may smooth on a coarse grid: its code loads first (the default scene's mesh is small)
      if (mayTakeTwoLevel(raw.positions.length / 3)) await loadTwoLevelPath();
      const prepared = prepareMesh(
        raw.positions,
        raw.indices,
        request.smoothing,
        (fraction, stage) => reply({ type: 'progress', jobId, stage, fraction }),
        request.creases,
        (unsmoothed) => {
          if (unsmoothed.triangleCount >= bigMeshTriangles) heldBack = unsmoothed;
          else
            handOver(
              wantsCurvatures
                ? {
                    ...unsmoothed,
                    positions: unsmoothed.positions.slice(),
                    indices: unsmoothed.indices.slice(),
                    shadingNormals: unsmoothed.shadingNormals.slice(),
                  }
                : unsmoothed,
            );
        },
        source.kind === 'triangles', // transferred here: ours to free once welded
        bigMeshTriangles,
      );
      current = prepared; // its smoothedNormals go to the app: re-smoothing never reads them
      currentJob = jobId;
      const prepareMilliseconds = performance.now() - start;
      // The curvatures asked with the mesh go before its n_s: the app then has them when n_s
      // arrives and draws no stand-in between the two (the shape operator, whose first draw
      // on a software rasteriser took 90-135 ms, longer than the curvatures: issue 14).
      if (heldBack && wantsCurvatures) reply({ type: 'progress', jobId, stage: 'vertex curvature', fraction: 1 });
      await replyCurvatures(prepared, [
        ...(jobs.shading ? [{ jobId: jobs.shading, normals: prepared.shadingNormals }] : []),
        ...(jobs.smoothed
          ? [{ jobId: jobs.smoothed, normals: prepared.smoothedNormals, paired: { detailSigma: request.smoothing.detailSigma } }]
          : []),
      ]);
      if (heldBack) handOver(heldBack);
      reply({ type: 'prepared', jobId, smoothedNormals: prepared.smoothedNormals, prepareMilliseconds }, [prepared.smoothedNormals.buffer]);
    } else if (request.type === 'vertexCurvature') {
      const mesh = await shownMesh(jobId);
      await replyCurvatures(mesh, [{ jobId, normals: mesh.shadingNormals }]);
    } else if (request.type === 'sharpeningCurvatures') {
      const mesh = await shownMesh(jobId);
      if (request.normals.length !== mesh.positions.length) throw new Error('the normals belong to another mesh');
      if (request.detailSigma > 0 && mayTakeTwoLevel(mesh.vertexCount)) await loadTwoLevelPath();
      await replyCurvatures(mesh, [{ jobId, normals: request.normals, paired: { detailSigma: request.detailSigma } }]);
    } else if (request.type === 'scaleNormals') {
      if (!current) throw new Error('no mesh prepared yet');
      const start = performance.now();
      if (mayTakeTwoLevel(current.vertexCount)) await loadTwoLevelPath();
      const normals = await recomputeMultiScaleNormals(await smoothableMesh(jobId), request.sigmas);
      reply({ type: 'scaleNormals', jobId, normals, milliseconds: performance.now() - start }, [normals.buffer]);
    } else {
      if (!current) throw new Error('no mesh prepared yet');
      const start = performance.now();
      if (mayTakeTwoLevel(current.vertexCount)) await loadTwoLevelPath();
      const smoothedNormals = recomputeSmoothedNormals(await smoothableMesh(jobId), request.smoothing);
      reply({ type: 'smoothed', jobId, smoothing: request.smoothing, smoothedNormals, milliseconds: performance.now() - start }, [
        smoothedNormals.buffer,
      ]);
    }
  } catch (error) {
    reply({ type: 'error', jobId, message: error instanceof Error ? error.message : String(error) });
  }
}
