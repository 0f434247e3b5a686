/**
 * Promise front of the geometry Worker. Every request gets a job id; an answer to a job
 * that a newer request of the same kind has superseded is dropped. A prepare that arrives
 * while another is still running cancels it: the Worker is terminated and a fresh one is
 * given the last prepared mesh (so re-smoothing keeps working), then the new job. A
 * re-preparation of the shown mesh (new crease setting) that arrives while a new model is
 * being prepared does not cancel it: it is queued behind it and applies to that model.
 */
import type { ModelId } from '../settings/Settings.ts';
import type { CreaseSetting } from '../geometry/creaseChoice.ts';
import type { SmoothingSetting } from '../geometry/prepareMesh.ts';
import type {
  CurvatureJobs,
  GeometryRequest,
  GeometryResponse,
  MeshReply,
  PreparedGeometry,
  UnsmoothedGeometry,
} from './geometryProtocol.ts';

/**
 * Test hook (tests/e2e/startup.spec.ts): while globalThis.__shadingTestHooks.smoothingReply
 * is a pending promise, a prepare's smoothed normals are held back until it settles, so a
 * test can look at the plain first frame.
 */
interface TestHooks {
  smoothingReply?: Promise<unknown>;
  /** Stands in for BIG_MESH_TRIANGLES (tests/e2e/loadingLarge.spec.ts). */
  bigMeshTriangles?: number;
}
const testHooks = () => (globalThis as { __shadingTestHooks?: TestHooks }).__shadingTestHooks;

const markedAnswers = new Set<string>();

/**
 * From this many triangles on, a mesh is big: a new sigma rebuilds its smoothing inputs
 * (40 MB on 2M triangles) rather than keeping them, and when its first frame needs K(n) and
 * K(n_s) it is handed over only with them, without a plain frame first: the app and the
 * Worker would otherwise both hold its arrays while the Worker computes them (46 MB, issue 14).
 */
export const BIG_MESH_TRIANGLES = 1_000_000;

/** Which curvatures a prepare goes on to compute unasked: K(n), and K(n_s) of the sigma it smooths at. */
export interface Curvatures {
  shading: boolean;
  smoothed: boolean;
}
const NO_CURVATURES: Curvatures = { shading: false, smoothed: false };

export class SupersededError extends Error {
  constructor() {
    super('superseded by a newer request');
  }
}

interface Pending {
  resolve: (response: GeometryResponse) => void;
  reject: (error: Error) => void;
  onProgress?: (stage: string, fraction: number) => void;
  onUnsmoothed?: (geometry: UnsmoothedGeometry) => void;
}

export class GeometryWorkerClient {
  private worker: Worker;
  private readonly pending = new Map<number, Pending>();
  private nextJobId = 1;
  private latestPrepare = 0;
  /** Newest smoothing or curvature job per channel: the two sides of a comparison work independently. */
  private readonly latestSmooth = new Map<string, number>();
  /** Job id of the newest prepare the Worker has not answered, 0 when none. */
  private preparing = 0;
  /** Job id of the newest prepare of a new model (not of the shown mesh) not yet answered, 0 when none. */
  private preparingModel = 0;
  private lastPrepared: PreparedGeometry | null = null;
  /**
   * The arrays the newest 'unsmoothed' reply gave the app, by prepare job, even when a newer
   * request superseded that job: a re-preparation queued behind it applies to that mesh. The
   * Worker asks for copies of them when a job needs arrays it gave away ('needMesh').
   */
  private givenMesh: { meshJob: number; geometry: UnsmoothedGeometry } | null = null;
  /**
   * The K(n) and the pairs of K(n_s) the newest prepare answers unasked (prepare's
   * `curvatures`), handed to the first vertexCurvature() that asks for them;
   * `smoothedNormals` is the n_s the app got, by which (and its detail floor) it asks for them.
   */
  private eager: {
    prepareJob: number;
    shading: { jobId: number; response: Promise<GeometryResponse> } | null;
    smoothed: { jobId: number; response: Promise<GeometryResponse> } | null;
    smoothedNormals: Float32Array | null;
    detailSigma: number;
  } | null = null;

  constructor() {
    this.worker = this.spawn();
  }

  private spawn(): Worker {
    const worker = new Worker(new URL('./geometryWorker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<GeometryResponse>) => this.receive(event.data);
    worker.onerror = (event) => {
      event.preventDefault();
      if (worker !== this.worker) return;
      const error = new Error(`geometry worker failed: ${event.message || 'unknown error'}`);
      for (const job of this.pending.values()) job.reject(error);
      this.pending.clear();
    };
    return worker;
  }

  /** Cancels whatever the Worker is doing; the new one starts from the last prepared mesh. */
  private restart(): void {
    this.worker.terminate();
    const superseded = new SupersededError();
    for (const job of this.pending.values()) job.reject(superseded);
    this.pending.clear();
    this.preparing = this.preparingModel = 0;
    this.worker = this.spawn();
    if (this.lastPrepared) {
      // structured clone: the new Worker holds copies, and never asks for them
      const meshJob = this.nextJobId++;
      this.worker.postMessage({ type: 'adopt', jobId: meshJob, meshJob, geometry: this.lastPrepared } satisfies GeometryRequest);
    }
  }

  /** Copies of the arrays prepare job `meshJob` gave the app, for the Worker that asked. */
  private answerNeedMesh(meshJob: number): void {
    const given = this.givenMesh?.meshJob === meshJob ? this.givenMesh.geometry : null;
    const mesh = given && {
      positions: given.positions.slice(),
      indices: given.indices.slice(),
      shadingNormals: given.shadingNormals.slice(),
    };
    this.worker.postMessage(
      { type: 'mesh', meshJob, mesh } satisfies MeshReply,
      mesh ? [mesh.positions.buffer, mesh.indices.buffer, mesh.shadingNormals.buffer] : [],
    );
  }

  /**
   * `onUnsmoothed` gets the mesh before its smoothed normals (for a plain first frame); the
   * promise the whole. `curvatures`: the Worker goes on to K(n) and K(n_s) of the mesh
   * (the vertex estimator's first frame), handed to vertexCurvature() when it asks.
   */
  prepareBuiltin(
    id: ModelId,
    tessellation: number,
    smoothing: SmoothingSetting,
    creases: CreaseSetting,
    onProgress?: Pending['onProgress'],
    onUnsmoothed?: Pending['onUnsmoothed'],
    curvatures: Curvatures = NO_CURVATURES,
  ): Promise<PreparedGeometry> {
    return this.prepare({ kind: 'builtin', id, tessellation }, smoothing, creases, onProgress, onUnsmoothed, curvatures);
  }

  prepareTriangles(
    positions: Float32Array,
    indices: Uint32Array | null,
    smoothing: SmoothingSetting,
    creases: CreaseSetting,
    onProgress?: Pending['onProgress'],
    onUnsmoothed?: Pending['onUnsmoothed'],
    curvatures: Curvatures = NO_CURVATURES,
  ): Promise<PreparedGeometry> {
    return this.prepare({ kind: 'triangles', positions, indices }, smoothing, creases, onProgress, onUnsmoothed, curvatures);
  }

  /** The shown mesh (or the model being prepared, once it is) prepared again with another crease setting. */
  prepareShown(smoothing: SmoothingSetting, creases: CreaseSetting, onProgress?: Pending['onProgress']): Promise<PreparedGeometry> {
    return this.prepare({ kind: 'shown' }, smoothing, creases, onProgress);
  }

  /**
   * Mean curvature x model radius per vertex of the last prepared mesh, and its CPU cost:
   * K(n) of its shading normals; or, given `normals` (sent as a copy), the pairs the vertex
   * estimator's n' reads ('sharpeningCurvatures', with the side's detail floor). A newer
   * request on the same channel supersedes this one.
   */
  async vertexCurvature(
    normals?: Float32Array,
    channel = 'shading',
    detailSigma = 0,
  ): Promise<{ curvature: Float32Array; milliseconds: number }> {
    const preparedWith = this.latestPrepare;
    const key = `curvature:${channel}`;
    const eager = this.takeEager(normals, detailSigma);
    const jobId = eager?.jobId ?? this.nextJobId++;
    this.latestSmooth.set(key, jobId);
    const copy = eager ? undefined : normals?.slice();
    const superseded = () => jobId !== this.latestSmooth.get(key) || preparedWith !== this.latestPrepare;
    let response: GeometryResponse;
    try {
      response = await (eager?.response ??
        this.request(
          copy ? { type: 'sharpeningCurvatures', jobId, normals: copy, detailSigma } : { type: 'vertexCurvature', jobId },
          copy ? [copy.buffer] : [],
        ));
    } catch (error) {
      // asked of a mesh a newer prepare replaced (whose arrays the app may no longer have)
      throw superseded() ? new SupersededError() : error;
    }
    if (superseded()) throw new SupersededError();
    if (response.type !== 'vertexCurvature') throw new Error('unexpected worker reply');
    return { curvature: response.curvature, milliseconds: response.milliseconds };
  }

  /** Smoothed normals of the last prepared mesh; a newer request on the same channel supersedes this one. */
  async smooth(smoothing: SmoothingSetting, channel: string): Promise<Float32Array> {
    const jobId = this.nextJobId++;
    const preparedWith = this.latestPrepare;
    this.latestSmooth.set(channel, jobId);
    const response = await this.request({ type: 'smooth', jobId, smoothing });
    // a prepare sent after this job makes its answer belong to the previous mesh
    if (jobId !== this.latestSmooth.get(channel) || preparedWith !== this.latestPrepare) throw new SupersededError();
    if (response.type !== 'smoothed') throw new Error('unexpected worker reply');
    return response.smoothedNormals;
  }

  /** Exaggerated shading's normals at `sigmas` (per cent of the model radius), concatenated; a newer request on the same channel supersedes this one. */
  async scaleNormals(sigmas: number[], channel: string): Promise<{ normals: Float32Array; milliseconds: number }> {
    const jobId = this.nextJobId++;
    const preparedWith = this.latestPrepare;
    const key = `scales:${channel}`;
    this.latestSmooth.set(key, jobId);
    const response = await this.request({ type: 'scaleNormals', jobId, sigmas });
    if (jobId !== this.latestSmooth.get(key) || preparedWith !== this.latestPrepare) throw new SupersededError();
    if (response.type !== 'scaleNormals') throw new Error('unexpected worker reply');
    return { normals: response.normals, milliseconds: response.milliseconds };
  }

  /** Stops the Worker; what was pending rejects as superseded (nobody wants it any more). */
  dispose(): void {
    this.worker.terminate();
    const superseded = new SupersededError();
    for (const job of this.pending.values()) job.reject(superseded);
    this.pending.clear();
  }

  /** The curvature a prepare answered unasked for these normals (none: K(n); n_s: K(n_s)), once. */
  private takeEager(normals: Float32Array | undefined, detailSigma: number): { jobId: number; response: Promise<GeometryResponse> } | null {
    const eager = this.eager;
    if (!eager || eager.prepareJob !== this.latestPrepare) return null;
    if (!normals) {
      const taken = eager.shading;
      eager.shading = null;
      return taken;
    }
    if (normals !== eager.smoothedNormals || detailSigma !== eager.detailSigma) return null;
    const taken = eager.smoothed;
    eager.smoothed = null;
    return taken;
  }

  /** Registers a reply the Worker will send unasked under a job id of its own. */
  private expect(): { jobId: number; response: Promise<GeometryResponse> } {
    const jobId = this.nextJobId++;
    const response = new Promise<GeometryResponse>((resolve, reject) => this.pending.set(jobId, { resolve, reject }));
    response.catch(() => undefined); // superseded before anyone asked: nobody waits for it
    return { jobId, response };
  }

  private async prepare(
    source: Extract<GeometryRequest, { type: 'prepare' }>['source'],
    smoothing: SmoothingSetting,
    creases: CreaseSetting,
    onProgress?: Pending['onProgress'],
    onUnsmoothed?: Pending['onUnsmoothed'],
    curvatures: Curvatures = NO_CURVATURES,
  ): Promise<PreparedGeometry> {
    // Cancelling a new model's preparation would lose it: the shown mesh's re-preparation waits behind it.
    if (this.preparing !== 0 && !(source.kind === 'shown' && this.preparingModel !== 0)) this.restart();
    const jobId = this.nextJobId++;
    this.latestPrepare = jobId;
    this.preparing = jobId;
    const shading = curvatures.shading ? this.expect() : null;
    const smoothed = curvatures.smoothed ? this.expect() : null;
    this.eager =
      shading || smoothed ? { prepareJob: jobId, shading, smoothed, smoothedNormals: null, detailSigma: smoothing.detailSigma } : null;
    const curvatureJobs: CurvatureJobs = { shading: shading?.jobId, smoothed: smoothed?.jobId };
    if (source.kind !== 'shown') this.preparingModel = jobId;
    const transfer = source.kind === 'triangles' ? [source.positions.buffer, ...(source.indices ? [source.indices.buffer] : [])] : [];
    let unsmoothed: UnsmoothedGeometry | null = null;
    const received = (geometry: UnsmoothedGeometry) => {
      unsmoothed = geometry;
      this.givenMesh = { meshJob: jobId, geometry };
      if (jobId !== this.latestPrepare || !onUnsmoothed) return;
      // the app may show this mesh from now on: a restarted Worker must smooth this one
      // (its smoothedNormals are never read there; the shading normals stand in)
      this.lastPrepared = { ...geometry, smoothedNormals: geometry.shadingNormals, prepareMilliseconds: NaN };
      onUnsmoothed(geometry);
    };
    let response: GeometryResponse;
    try {
      response = await this.request(
        {
          type: 'prepare',
          jobId,
          source,
          smoothing,
          creases,
          curvatureJobs,
          bigMeshTriangles: testHooks()?.bigMeshTriangles ?? BIG_MESH_TRIANGLES,
        } as GeometryRequest,
        transfer,
        onProgress,
        received,
      );
      const hold = testHooks()?.smoothingReply;
      if (hold) await hold;
    } finally {
      if (this.preparing === jobId) this.preparing = 0;
      if (this.preparingModel === jobId) this.preparingModel = 0;
    }
    if (jobId !== this.latestPrepare) throw new SupersededError();
    if (response.type !== 'prepared' || !unsmoothed) throw new Error('unexpected worker reply');
    const geometry: PreparedGeometry = {
      ...(unsmoothed as UnsmoothedGeometry),
      smoothedNormals: response.smoothedNormals,
      prepareMilliseconds: response.prepareMilliseconds,
    };
    this.lastPrepared = geometry;
    if (this.eager?.prepareJob === jobId) this.eager.smoothedNormals = geometry.smoothedNormals;
    return geometry;
  }

  private request(
    message: GeometryRequest,
    transfer: Transferable[] = [],
    onProgress?: Pending['onProgress'],
    onUnsmoothed?: Pending['onUnsmoothed'],
  ): Promise<GeometryResponse> {
    return new Promise((resolve, reject) => {
      this.pending.set(message.jobId, { resolve, reject, onProgress, onUnsmoothed });
      this.worker.postMessage(message, transfer);
    });
  }

  private receive(response: GeometryResponse): void {
    // the start-up stages (scripts/benchStartup.mjs --stages): the first answer of each kind
    if (!markedAnswers.has(response.type)) {
      markedAnswers.add(response.type);
      performance.mark(`shading: worker ${response.type}`);
    }
    if (response.type === 'needMesh') {
      this.answerNeedMesh(response.meshJob);
      return;
    }
    const job = this.pending.get(response.jobId);
    if (!job) return;
    if (response.type === 'progress') {
      job.onProgress?.(response.stage, response.fraction);
      return;
    }
    if (response.type === 'unsmoothed') {
      job.onUnsmoothed?.(response.geometry);
      return;
    }
    this.pending.delete(response.jobId);
    if (response.type === 'error') job.reject(new Error(response.message));
    else job.resolve(response);
  }
}
