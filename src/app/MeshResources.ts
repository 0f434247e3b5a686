/**
 * The shown mesh's data: its one BufferGeometry and the attributes derived from it in the
 * geometry Worker, each asked for with ensure(request) and cached by mesh generation and
 * parameters:
 * - n_s, the smoothed normals of a side's sigma and detail floor (the right side's come with the mesh);
 * - K(n), the per-vertex mean curvature of the shading normals, once per mesh;
 * - per vertex K(n_b) and K(n_s) of a side's smoothed normals and detail floor (the vertex
 *   estimator's K(n') = (1 + lambda) K(n_b) - lambda K(n_s), n_b = n_d, or n without a floor);
 * - K(n) and K(n'_v) of a side's sharpened vertex normals normalize(n + lambda (n - n_s)) (vertex-exact);
 * - exaggerated shading's normals at several scales, of a side's sigma_0 and count.
 * A request fills a slot (its kind and side). While new parameters are computed the slot
 * still shows its previous values, so dragging sigma or lambda never falls back to another
 * variant for a frame; the app's ready() waits for the fresh ones. Two slots asking the same
 * share one result. A new mesh empties every slot: what was pending for the old one is
 * dropped when it arrives (the Worker also answers it as superseded).
 */
import { messageOf } from './errorMessage.ts';
import * as THREE from 'three';
import type { Settings } from '../settings/Settings.ts';
import { sideSettings, type CompareSide } from '../settings/compareSides.ts';
import type { ShaderVariant } from '../render/shaderVariant.ts';
import type { PreparedGeometry, UnsmoothedGeometry } from '../workers/geometryProtocol.ts';
import { exaggeratedShadingSigmas } from '../geometry/multiScaleNormals.ts';
import type { MessageTopic } from './messageTopic.ts';
import { GeometryWorkerClient, SupersededError } from '../workers/GeometryWorkerClient.ts';
import type { SmoothingSetting } from '../settings/smoothing.ts';
import { syncGeometryAttributes } from './geometryAttributes.ts';

/** What can be asked of the shown mesh. 'probe' smooths for the pixel probe on a channel of its own. */
export type MeshAttributeRequest =
  | { kind: 'smoothedNormal'; side: CompareSide | 'probe'; smoothing: SmoothingSetting }
  | { kind: 'shadingCurvature' }
  | { kind: 'smoothedCurvature'; side: CompareSide; smoothedNormals: Float32Array; detailSigma: number }
  | { kind: 'sharpenedCurvature'; side: CompareSide; smoothedNormals: Float32Array; lambda: number }
  /** Exaggerated shading's normals at sigma_i = 2^i sigma0, i < count, concatenated. */
  | { kind: 'scaleNormals'; side: CompareSide; sigma0: number; count: number };

/** The mesh shown; prepareMilliseconds is NaN while its smoothed normals are still coming. */
export type ShownGeometry = UnsmoothedGeometry & { prepareMilliseconds: number };

/** Facts about the shown mesh, for the UI and tests. */
export type ModelInfo = Pick<
  ShownGeometry,
  'vertexCount' | 'triangleCount' | 'radius' | 'meanEdgeLength' | 'prepareMilliseconds' | 'creaseAngle' | 'creaseEdgeCount'
>;

export interface MeshResourceEvents {
  /** A mesh was shown or an attribute arrived: the variants that waited for it can be drawn. */
  changed(): void;
  progress(label: string, fraction: number | null): void;
  error(message: string, topic: MessageTopic): void;
  resolved(topic: MessageTopic, startedAt: number): void;
  /** Work the app's ready() must wait for. */
  track(work: Promise<unknown>): void;
}

interface Entry {
  generation: number;
  /** What the values are computed from (compared by identity). */
  params: readonly unknown[];
  /** The values once they arrived. */
  value: Float32Array | null;
  promise: Promise<Float32Array>;
}

export class MeshResources {
  private shown: ShownGeometry | null = null;
  /** Counts the meshes shown: an entry of an older one is never used. */
  private generation = 0;
  /** The newest entry asked for per slot (`kind:side`). */
  private readonly slots = new Map<string, Entry>();
  /** Per slot, the last entry that arrived, shown while a newer one is computed. */
  private readonly previous = new Map<string, Entry>();
  /** Settles when the newest mesh preparation does; null when none is running. */
  private incoming: Promise<void> | null = null;
  /** Worker time of the last K(n), in ms (NaN before the first). */
  shadingCurvatureMilliseconds = NaN;
  /** Worker time of the last K(n_s) or K(n'_v), in ms (NaN before the first). */
  sharpeningCurvatureMilliseconds = NaN;
  /** Worker time of the last multi-scale normals, in ms (NaN before the first). */
  scaleNormalsMilliseconds = NaN;
  /** Each scale's part of a multi-scale result, made once (the attributes compare arrays by identity). */
  private readonly scaleViews = new WeakMap<Float32Array, Float32Array[]>();

  constructor(
    private readonly worker: GeometryWorkerClient,
    /** The mesh whose geometry this fills. */
    private readonly mesh: THREE.Mesh,
    private readonly events: MeshResourceEvents,
  ) {}

  get info(): ShownGeometry | null {
    return this.shown;
  }

  modelInfo(): ModelInfo | null {
    if (!this.shown) return null;
    const { vertexCount, triangleCount, radius, meanEdgeLength, prepareMilliseconds, creaseAngle, creaseEdgeCount } = this.shown;
    return { vertexCount, triangleCount, radius, meanEdgeLength, prepareMilliseconds, creaseAngle, creaseEdgeCount };
  }

  /** A mesh is shown or on its way. */
  get hasMesh(): boolean {
    return this.shown !== null || this.incoming !== null;
  }

  /**
   * Shows the mesh a Worker preparation gives: first without its smoothed normals (a plain
   * frame is drawn at once), then the same mesh with those of `smoothing`, which keeps its GPU
   * buffers. No smoothing is started meanwhile: the preparation brings the current widths'.
   * Rejects as the preparation does (the shown mesh then stays).
   */
  async prepare(
    smoothing: SmoothingSetting,
    run: (unsmoothed: (geometry: UnsmoothedGeometry) => void) => Promise<PreparedGeometry>,
  ): Promise<void> {
    let settle = (): void => undefined;
    const incoming = new Promise<void>((resolve) => (settle = resolve));
    this.incoming = incoming;
    try {
      this.show(await run((geometry) => this.show(geometry, null)), smoothing);
    } finally {
      if (this.incoming === incoming) this.incoming = null;
      settle();
    }
  }

  /** The attribute for exactly these parameters, computed once per mesh. */
  ensure(request: MeshAttributeRequest): Promise<Float32Array> {
    const incoming = this.incoming;
    if (request.kind === 'smoothedNormal' && incoming) return incoming.then(() => this.ensure(request));
    if (!this.shown) return Promise.reject(new Error('no mesh is shown'));
    return this.entryFor(request).promise;
  }

  /** What the request's slot shows now (the values of its previous parameters until the new ones arrive), asking for it if needed. */
  current(request: MeshAttributeRequest): Float32Array | null {
    if (!this.shown) return null;
    if (!(request.kind === 'smoothedNormal' && this.incoming)) this.entryFor(request);
    return this.shownEntry(slotOf(request))?.value ?? null;
  }

  /** The smoothed normals a side shows now, with their widths. */
  smoothedNormals(side: CompareSide): { smoothing: SmoothingSetting; normals: Float32Array } | null {
    const entry = this.shownEntry(`smoothedNormal:${side}`);
    if (!entry?.value) return null;
    const [sigma, detailSigma] = entry.params as [number, number];
    return { smoothing: { sigma, detailSigma }, normals: entry.value };
  }

  /** Exaggerated shading's normals a side shows now, one array per scale, with their parameters. */
  scaleNormals(side: CompareSide): { sigma0: number; count: number; scales: Float32Array[] } | null {
    const entry = this.shownEntry(`scaleNormals:${side}`);
    if (!entry?.value) return null;
    const [sigma0, count] = entry.params as [number, number];
    let scales = this.scaleViews.get(entry.value);
    if (!scales) {
      const size = entry.value.length / count;
      scales = Array.from({ length: count }, (_, i) => entry.value!.subarray(i * size, (i + 1) * size));
      this.scaleViews.set(entry.value, scales);
    }
    return { sigma0, count, scales };
  }

  /**
   * Asks for the smoothing each side's widths need. The left side gets a buffer of its own
   * only while it is compared, reads smoothed normals, and its widths differ (`left`).
   */
  askSmoothing(smoothing: SmoothingSetting, left: SmoothingSetting | null): void {
    if (left === null) this.releaseLeftSmoothing();
    this.current({ kind: 'smoothedNormal', side: 'right', smoothing });
    if (left !== null) this.current({ kind: 'smoothedNormal', side: 'left', smoothing: left });
  }

  /** The left side no longer shows smoothed normals of its own. */
  releaseLeftSmoothing(): void {
    this.slots.delete('smoothedNormal:left');
    this.previous.delete('smoothedNormal:left');
  }

  /** The pixel probe's n_s of the left side's widths, shown by the left side until it is released. */
  lendLeftSmoothing(smoothing: SmoothingSetting, normals: Float32Array): void {
    this.lendSlot('smoothedNormal:left', {
      generation: this.generation,
      params: [smoothing.sigma, smoothing.detailSigma],
      value: normals,
      promise: Promise.resolve(normals),
    });
  }

  /**
   * The per-vertex curvatures a vertex-estimator variant reads: K(n) where it reads it, and
   * for n' its side's pair (K(n_b), K(n_s)), or (K(n), K(n'_v)) for vertex-exact; null while
   * any is missing (its computation is then started).
   */
  vertexCurvatures(variant: ShaderVariant, settings: Settings): { shading: Float32Array | null; sharpening: Float32Array | null } | null {
    if (!this.shown || !variant.needsVertexCurvature) return null;
    const shading = variant.readsShadingCurvature ? this.current({ kind: 'shadingCurvature' }) : null;
    if (variant.readsShadingCurvature && !shading) return null;
    let sharpening: Float32Array | null = null;
    if (variant.sharpeningCurvature) {
      const side: CompareSide = variant.readsLeftSharpeningCurvature ? 'left' : 'right';
      const smoothed = this.smoothedNormals(variant.readsLeftSmoothedNormal ? 'left' : 'right');
      if (!smoothed) return null;
      const smoothedNormals = smoothed.normals;
      sharpening = this.current(
        variant.sharpeningCurvature === 'smoothed'
          ? { kind: 'smoothedCurvature', side, smoothedNormals, detailSigma: smoothed.smoothing.detailSigma }
          : { kind: 'sharpenedCurvature', side, smoothedNormals, lambda: sideSettings(settings, side).lambdaSharp },
      );
      if (!sharpening) return null;
    }
    return { shading, sharpening };
  }

  /**
   * Gives the mesh exactly the optional attributes the variants read: one added is
   * uploaded once, one no variant reads any more is freed, GPU buffer included.
   */
  attach(variants: ShaderVariant[], settings: Settings): void {
    if (!this.shown) return;
    const vertexData = variants.map((variant) => ({ variant, data: this.vertexCurvatures(variant, settings) }));
    const sharpeningFor = (left: boolean) =>
      vertexData.find(({ variant, data }) => data?.sharpening && variant.readsLeftSharpeningCurvature === left)?.data?.sharpening ?? null;
    syncGeometryAttributes(this.mesh.geometry, this.shown, {
      smoothNormal: variants.some((v) => v.needsSmoothedNormal && !v.readsLeftSmoothedNormal)
        ? (this.smoothedNormals('right')?.normals ?? null)
        : null,
      smoothNormalLeft: variants.some((v) => v.readsLeftSmoothedNormal) ? (this.smoothedNormals('left')?.normals ?? null) : null,
      vertexCurvature: vertexData.find(({ data }) => data?.shading)?.data?.shading ?? null,
      sharpeningCurvature: sharpeningFor(false),
      sharpeningCurvatureLeft: sharpeningFor(true),
      scaleNormals: this.scalesRead(variants, 'right'),
      scaleNormalsLeft: this.scalesRead(variants, 'left'),
    });
  }

  /** The scales a variant of `side` reads (its count of the shown normals), none if no variant does. */
  private scalesRead(variants: ShaderVariant[], side: CompareSide): Float32Array[] {
    const count = Math.max(0, ...variants.map((v) => (v.scaleNormals?.side === side ? v.scaleNormals.count : 0)));
    return count > 0 ? (this.scaleNormals(side)?.scales.slice(0, count) ?? []) : [];
  }

  /** A prepared mesh; a new one (other positions) gets a new BufferGeometry and forgets every attribute. */
  private show(prepared: UnsmoothedGeometry | PreparedGeometry, smoothing: SmoothingSetting | null): void {
    if (this.shown?.positions !== prepared.positions) {
      this.mesh.geometry.dispose();
      this.mesh.geometry = new THREE.BufferGeometry(); // attach() fills it
      this.mesh.visible = true;
      this.generation++;
      this.slots.clear();
      this.previous.clear();
      this.shadingCurvatureMilliseconds = this.sharpeningCurvatureMilliseconds = this.scaleNormalsMilliseconds = NaN;
    }
    this.shown = { ...prepared, prepareMilliseconds: 'prepareMilliseconds' in prepared ? prepared.prepareMilliseconds : NaN };
    // smoothing asked of the mesh before is asked again once it is needed
    for (const side of ['right', 'left'])
      if (this.slots.get(`smoothedNormal:${side}`)?.value === null) this.slots.delete(`smoothedNormal:${side}`);
    if (smoothing !== null && 'smoothedNormals' in prepared) {
      const normals = prepared.smoothedNormals;
      this.lendSlot('smoothedNormal:right', {
        generation: this.generation,
        params: [smoothing.sigma, smoothing.detailSigma],
        value: normals,
        promise: Promise.resolve(normals),
      });
    } else {
      this.slots.delete('smoothedNormal:right');
      this.previous.delete('smoothedNormal:right');
    }
    this.events.changed();
  }

  private lendSlot(slot: string, entry: Entry): void {
    this.slots.set(slot, entry);
    this.previous.set(slot, entry);
  }

  private shownEntry(slot: string): Entry | undefined {
    const entry = this.slots.get(slot);
    return entry?.value ? entry : this.previous.get(slot);
  }

  private entryFor(request: MeshAttributeRequest): Entry {
    const slot = slotOf(request);
    const params = this.paramsOf(request);
    const own = this.slots.get(slot);
    if (own && sameParams(own.params, params)) return own;
    if (own?.value) this.previous.set(slot, own);
    const kind = `${request.kind}:`;
    const shared = [...this.slots].find(([name, entry]) => name.startsWith(kind) && sameParams(entry.params, params))?.[1];
    const entry = shared ?? this.start(request, slot, params);
    this.slots.set(slot, entry);
    return entry;
  }

  private paramsOf(request: MeshAttributeRequest): unknown[] {
    switch (request.kind) {
      case 'smoothedNormal':
        return [request.smoothing.sigma, request.smoothing.detailSigma];
      case 'shadingCurvature':
        return [this.shown?.shadingNormals];
      case 'smoothedCurvature':
        return [request.smoothedNormals, request.detailSigma];
      case 'sharpenedCurvature':
        return [request.smoothedNormals, request.lambda];
      case 'scaleNormals':
        return [request.sigma0, request.count];
    }
  }

  private start(request: MeshAttributeRequest, slot: string, params: unknown[]): Entry {
    const generation = this.generation;
    const startedAt = performance.now();
    const smoothing = request.kind === 'smoothedNormal' || request.kind === 'scaleNormals';
    // the probe's smoothing is its own business: no progress bar, no message
    const announced = !(request.kind === 'smoothedNormal' && request.side === 'probe');
    const entry: Entry = { generation, params, value: null, promise: Promise.resolve(new Float32Array(0)) };
    entry.promise = this.compute(request).then((value) => {
      if (generation !== this.generation) throw new SupersededError();
      entry.value = value;
      if (this.slots.get(slot) === entry) this.previous.set(slot, entry);
      return value;
    });
    const what = request.kind === 'scaleNormals' ? `Smoothing normals at ${request.count} scales` : 'Smoothing normals';
    if (smoothing && announced) this.events.progress(request.side === 'left' ? `${what} (left side)` : what, 0);
    const held = () => [...this.slots.values()].includes(entry);
    this.events.track(
      entry.promise
        .then(
          () => {
            if (smoothing) {
              if (!announced) return;
              this.events.changed();
              this.events.resolved('smoothing', startedAt);
            } else if (held()) {
              this.events.changed();
              this.events.resolved('vertex-curvature', performance.now());
            }
          },
          (error: unknown) => {
            if (this.slots.get(slot) === entry) this.slots.delete(slot); // asked again on next need
            if (error instanceof SupersededError || !announced) return;
            if (request.kind === 'scaleNormals')
              this.events.error(`Could not smooth the normals at several scales: ${messageOf(error)}`, 'smoothing');
            else if (smoothing) this.events.error(`Could not smooth the normals: ${messageOf(error)}`, 'smoothing');
            else this.events.error(`Could not compute the vertex curvature: ${messageOf(error)}`, 'vertex-curvature');
          },
        )
        .finally(() => {
          // both sides may smooth at once: the bar goes when the last one is done
          if (smoothing && announced && !this.smoothingPending()) this.events.progress('', null);
        }),
    );
    return entry;
  }

  private smoothingPending(): boolean {
    return ['smoothedNormal', 'scaleNormals'].some((kind) =>
      ['right', 'left'].some((side) => this.slots.get(`${kind}:${side}`)?.value === null),
    );
  }

  private async compute(request: MeshAttributeRequest): Promise<Float32Array> {
    if (request.kind === 'smoothedNormal') return this.worker.smooth(request.smoothing, request.side);
    if (request.kind === 'scaleNormals') {
      const sigmas = exaggeratedShadingSigmas(request.sigma0, request.count);
      const { normals, milliseconds } = await this.worker.scaleNormals(sigmas, request.side);
      this.scaleNormalsMilliseconds = milliseconds;
      return normals;
    }
    const shadingNormals = this.shown?.shadingNormals ?? new Float32Array(0);
    // vertex-exact's normals: its code loads on first use (the default scene has none)
    const sharpened = async (smoothedNormals: Float32Array, lambda: number) =>
      (await import('../geometry/sharpenedVertexNormals.ts')).sharpenedVertexNormals(shadingNormals, smoothedNormals, lambda);
    const { curvature, milliseconds } = await (request.kind === 'shadingCurvature'
      ? this.worker.vertexCurvature()
      : request.kind === 'smoothedCurvature'
        ? this.worker.vertexCurvature(request.smoothedNormals, `smoothed-${request.side}`, request.detailSigma)
        : this.worker.vertexCurvature(await sharpened(request.smoothedNormals, request.lambda), `sharpened-${request.side}`));
    if (request.kind === 'shadingCurvature') this.shadingCurvatureMilliseconds = milliseconds;
    else this.sharpeningCurvatureMilliseconds = milliseconds;
    return curvature;
  }
}

function slotOf(request: MeshAttributeRequest): string {
  return `${request.kind}:${'side' in request ? request.side : 'right'}`;
}

function sameParams(a: readonly unknown[], b: readonly unknown[]): boolean {
  return a.length === b.length && a.every((value, i) => value === b[i]);
}
