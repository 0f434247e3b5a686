/**
 * Brings a mesh to the screen through the geometry Worker: a built-in model (perhaps the
 * very preparation the entry module started before the viewer existed), a loaded file's
 * triangles, or the shown mesh split again at a new crease setting. Each reports its
 * progress, its failure (the shown mesh stays) or its success, and when it ends, has the
 * app ask for what the shown mesh still needs (a sigma moved meanwhile).
 */
import { messageOf } from './errorMessage.ts';
import type { ModelId, Settings } from '../settings/Settings.ts';
import type { CreaseSetting } from '../geometry/creaseChoice.ts';
import { SupersededError, type GeometryWorkerClient } from '../workers/GeometryWorkerClient.ts';
import type { MeshResources } from './MeshResources.ts';
import type { MessageTopic } from './messageTopic.ts';
import { curvaturesFor, takeEarlyPreparation } from './earlyStart.ts';
import { TEST_SURFACE_IDS, type TestSurfaceId } from '../models/curvatureTestSurfaces.ts';
import { smoothingOf } from '../settings/smoothing.ts';
import type { LegacyLinkConversion } from './legacyLink.ts';

export interface PreparationEvents {
  progress(label: string, fraction: number | null): void;
  error(message: string, topic: MessageTopic): void;
  resolved(topic: MessageTopic, startedAt: number): void;
  /** A preparation ended, however: push the state again. */
  ended(): void;
  /** A v=1 link's widths, converted for the model just shown (legacyLink.ts). */
  converted(patch: Partial<Settings>): void;
}

export class MeshPreparation {
  /** The built-in model shown, or null while a loaded file is shown (or none yet). */
  shownModel: ModelId | null = null;
  /** A v=1 link waiting for its model, whose mesh converts its widths (its chunk loading). */
  legacyLink: Promise<LegacyLinkConversion> | null = null;

  constructor(
    private readonly worker: GeometryWorkerClient,
    private readonly meshes: MeshResources,
    private readonly settings: () => Settings,
    private readonly events: PreparationEvents,
  ) {}

  /** The preparation a settings change starts (a new model, the hard edges again), or null. */
  forChange(previous: Settings, next: Settings): Promise<void> | null {
    const changed = (key: keyof Settings) => previous[key] !== next[key];
    const analytic = next.model !== 'bumpy' && next.model !== 'bunny'; // the scans have no tessellation
    if (changed('model') || (changed('tessellation') && analytic)) return this.builtin();
    if (changed('creases') || (changed('creaseAngle') && next.creases !== 'off')) return this.hardEdges();
    return null;
  }

  private async convertLegacyLink(): Promise<void> {
    if (!this.legacyLink) return;
    const patch = (await this.legacyLink).patchFor(this.meshes.modelInfo(), this.shownModel !== null);
    if (patch) this.events.converted(patch); // its set() starts the smoothing of the converted widths
  }

  /** The test surface shown, for its closed-form curvature; throws for any other model. */
  testSurface(): TestSurfaceId {
    const shown = this.shownModel;
    if (shown === null || !(TEST_SURFACE_IDS as readonly string[]).includes(shown)) {
      throw new Error(
        `the analytic estimator exists only for the test surfaces (${TEST_SURFACE_IDS.join(', ')}); the model shown is ${shown === null ? 'a loaded file' : `"${shown}"`}, which has no closed form`,
      );
    }
    return shown as TestSurfaceId;
  }

  /** The settings' built-in model. Never rejects: a failure is an error event. */
  async builtin(): Promise<void> {
    const settings = this.settings();
    const { model, tessellation } = settings;
    const smoothing = smoothingOf(settings);
    const startedAt = performance.now();
    this.events.progress(`Preparing ${model}`, 0);
    try {
      const progress = (stage: string, fraction: number) => this.events.progress(`${model}: ${stage}`, fraction);
      const creases = creaseSetting(settings);
      const curvatures = curvaturesFor(settings);
      // the entry module may have started this very preparation before the viewer existed
      await this.meshes.prepare(
        smoothing,
        (unsmoothed) =>
          takeEarlyPreparation(model, tessellation, smoothing, creases, curvatures, { progress, unsmoothed }) ??
          this.worker.prepareBuiltin(model, tessellation, smoothing, creases, progress, unsmoothed, curvatures),
      );
      this.shownModel = model;
      await this.convertLegacyLink();
      this.events.resolved('model', startedAt);
    } catch (error) {
      if (!(error instanceof SupersededError)) this.events.error(`Could not prepare model "${model}": ${messageOf(error)}`, 'model');
    } finally {
      this.events.progress('', null);
      this.events.ended();
    }
  }

  /** A mesh from outside (a file, a URL). Rejects, after an error event, with the same message; resolves when superseded. */
  async triangles(label: string, positions: Float32Array, indices: Uint32Array | null): Promise<void> {
    const settings = this.settings();
    const smoothing = smoothingOf(settings);
    const startedAt = performance.now();
    this.events.progress(`Preparing ${label}`, 0);
    try {
      await this.meshes.prepare(smoothing, (unsmoothed) =>
        this.worker.prepareTriangles(
          positions,
          indices,
          smoothing,
          creaseSetting(settings),
          (stage, fraction) => this.events.progress(`${label}: ${stage}`, fraction),
          unsmoothed,
          curvaturesFor(settings),
        ),
      );
      this.shownModel = null;
      await this.convertLegacyLink();
      this.events.resolved('model', startedAt);
    } catch (error) {
      if (error instanceof SupersededError) return;
      const message = `Could not prepare ${label}: ${messageOf(error)}`;
      this.events.error(message, 'model');
      throw new Error(message, { cause: error });
    } finally {
      this.events.progress('', null);
      this.events.ended();
    }
  }

  /** The shown mesh (a loaded file too: the Worker holds it) split again at the settings' crease setting. */
  async hardEdges(): Promise<void> {
    if (!this.meshes.hasMesh) return; // the next model gets the setting
    const settings = this.settings();
    const startedAt = performance.now();
    this.events.progress('Preparing the hard edges', 0);
    try {
      await this.meshes.prepare(smoothingOf(settings), () =>
        this.worker.prepareShown(smoothingOf(settings), creaseSetting(settings), (stage, fraction) =>
          this.events.progress(`hard edges: ${stage}`, fraction),
        ),
      );
      this.events.resolved('hard-edges', startedAt);
    } catch (error) {
      if (!(error instanceof SupersededError)) this.events.error(`Could not prepare the hard edges: ${messageOf(error)}`, 'hard-edges');
    } finally {
      this.events.progress('', null);
      this.events.ended();
    }
  }
}

function creaseSetting(settings: Settings): CreaseSetting {
  return { mode: settings.creases, angleDegrees: settings.creaseAngle };
}
