/**
 * The geometry Worker: welding, normals and smoothed normals off the main thread. It keeps
 * the last prepared mesh so that a new sigma only recomputes the smoothed normals.
 */
/// <reference lib="webworker" />
import { prepareMesh, recomputeSmoothedNormals, type PreparedMesh } from '../geometry/prepareMesh.ts';
import { builtinModel } from '../models/builtinModels.ts';
import { computeVertexCurvature } from '../geometry/vertexCurvature.ts';
import type { GeometryRequest, GeometryResponse } from './geometryProtocol.ts';

declare const self: DedicatedWorkerGlobalScope;

let current: PreparedMesh | null = null;

function reply(message: GeometryResponse, transfer: Transferable[] = []): void {
  self.postMessage(message, transfer);
}

// Requests are handled one at a time, in order, even where one awaits (the bunny's data).
let queue: Promise<void> = Promise.resolve();
self.onmessage = (event: MessageEvent<GeometryRequest>) => {
  queue = queue.then(() => handle(event.data));
};

async function handle(request: GeometryRequest): Promise<void> {
  const { jobId } = request;
  if (request.type === 'adopt') {
    current = request.geometry;
    return;
  }
  try {
    if (request.type === 'prepare') {
      const start = performance.now();
      const { source } = request;
      if (source.kind === 'shown' && !current) throw new Error('no mesh prepared yet');
      const raw = source.kind === 'builtin' ? await builtinModel(source.id, source.tessellation) : source.kind === 'shown' ? current! : source;
      const prepared = prepareMesh(raw.positions, raw.indices, request.sigma, (fraction, stage) =>
        reply({ type: 'progress', jobId, stage, fraction }), request.creases,
      );
      current = prepared;
      // Copies go to the app; the Worker keeps its own for later re-smoothing.
      const geometry = {
        ...prepared,
        positions: prepared.positions.slice(),
        indices: prepared.indices.slice(),
        shadingNormals: prepared.shadingNormals.slice(),
        smoothedNormals: prepared.smoothedNormals.slice(),
        prepareMilliseconds: performance.now() - start,
      };
      reply({ type: 'prepared', jobId, geometry }, [
        geometry.positions.buffer,
        geometry.indices.buffer,
        geometry.shadingNormals.buffer,
        geometry.smoothedNormals.buffer,
      ]);
    } else if (request.type === 'vertexCurvature' || request.type === 'curvatureOfNormals') {
      if (!current) throw new Error('no mesh prepared yet');
      const normals = request.type === 'curvatureOfNormals' ? request.normals : current.shadingNormals;
      if (normals.length !== current.positions.length) throw new Error('the normals belong to another mesh');
      const start = performance.now();
      const { meanCurvature } = computeVertexCurvature(current, normals);
      for (let i = 0; i < meanCurvature.length; i++) meanCurvature[i] *= current.radius;
      reply({ type: 'vertexCurvature', jobId, curvature: meanCurvature, milliseconds: performance.now() - start }, [meanCurvature.buffer]);
    } else {
      if (!current) throw new Error('no mesh prepared yet');
      const start = performance.now();
      const smoothedNormals = recomputeSmoothedNormals(current, request.sigma);
      reply({ type: 'smoothed', jobId, sigma: request.sigma, smoothedNormals, milliseconds: performance.now() - start }, [smoothedNormals.buffer]);
    }
  } catch (error) {
    reply({ type: 'error', jobId, message: error instanceof Error ? error.message : String(error) });
  }
}
