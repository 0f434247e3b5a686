/**
 * The viewer: one mesh, one camera, one directional light, drawn with the shading
 * material of the current mode. It owns the Settings and renders on demand: a frame is
 * drawn only when something changed.
 */
import { messageOf } from './errorMessage.ts';
import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Settings } from '../settings/Settings.ts';
import { applyPatch } from '../settings/validateSettings.ts';
import { ShadingMaterials } from '../render/ShadingMaterials.ts';
import { shaderVariant, type Measurement, type ShaderVariant } from '../render/shaderVariant.ts';
import type { FloatImage } from '../render/FloatReadback.ts';
import { ViewRenderer, type GpuResources } from '../render/ViewRenderer.ts';
import { ContextKeeper } from './ContextKeeper.ts';
import { CameraRig } from './CameraRig.ts';
import { compileEarly, firstFrameVariants, type EarlyPrograms } from '../render/compileEarly.ts';
import { StillFrameScheduler } from './StillFrameScheduler.ts';
import { GeometryWorkerClient } from '../workers/GeometryWorkerClient.ts';
import { MeshResources, type ModelInfo } from './MeshResources.ts';
import { MeshPreparation } from './MeshPreparation.ts';
import { VariantChooser } from './VariantChooser.ts';
import type { ViewReadback } from './ViewReadback.ts';
import { FrameLoop } from './FrameLoop.ts';
import { PendingWork } from './PendingWork.ts';
import { holdsStandIn } from './standIn.ts';
import { StartupMarks } from './startupMarks.ts';
import { Emitter } from './Emitter.ts';
import { LateChunk } from './LateChunk.ts';
import type { CapturedImage } from '../export/captureSize.ts';
import type { AppEvents } from './appEvents.ts';
import type { MessageTopic } from './messageTopic.ts';
import type { ProbeReading } from './probeReading.ts';
import { takeEarlyWorker } from './earlyStart.ts';
import { watchEarlyPress } from './earlyPress.ts';
import type { LegacyLinkConversion } from './legacyLink.ts';

const FIELD_OF_VIEW_DEGREES = 35;

export class ShadingApp {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera = new THREE.PerspectiveCamera(FIELD_OF_VIEW_DEGREES, 1, 0.1, 100);
  /** Its orbit controls come after the first frame (lateModules.ts); until then the camera looks at the origin. */
  private readonly cameraRig: CameraRig;
  /** The passes, read-backs and controls; the controls are made when it arrives. */
  private readonly lateChunk = new LateChunk(
    (late) => {
      this.materials.depthGradientFragmentShader = late.DEPTH_GRADIENT_FRAGMENT_SHADER;
      this.attachControls(late.OrbitControls);
    },
    (error) => this.events.emit('error', `Could not load part of the viewer: ${messageOf(error)}`),
  );
  private readonly stopWatchingEarlyPress: () => PointerEvent | null;
  private readonly resizeObserver = new ResizeObserver(() => this.resize());
  private readonly materials = new ShadingMaterials();
  private readonly worker = takeEarlyWorker() ?? new GeometryWorkerClient();
  private readonly mesh = new THREE.Mesh(new THREE.BufferGeometry(), undefined);
  private readonly events = new Emitter<AppEvents>();

  private settings: Settings;
  private readonly relay = {
    progress: (label: string, fraction: number | null) => this.events.emit('progress', label, fraction),
    error: (message: string, topic: MessageTopic) => this.events.emit('error', message, topic),
    resolved: (topic: MessageTopic, startedAt: number) => this.events.emit('resolved', topic, startedAt),
  };
  /** The mesh's geometry and what is derived from it (smoothed normals per side, vertex curvatures). */
  private readonly meshes = new MeshResources(this.worker, this.mesh, {
    ...this.relay,
    changed: () => this.applyAll(),
    track: (work) => this.work.track(work),
  });
  private readonly variants = new VariantChooser(
    this.meshes,
    () => this.settings,
    () => this.ready(),
  );
  private readonly preparation = new MeshPreparation(this.worker, this.meshes, () => this.settings, {
    ...this.relay,
    ended: () => this.applyAll(),
    converted: (patch) => void this.set(patch),
  });
  private readonly view: ViewRenderer;
  private readonly context: ContextKeeper;
  /** Measure and the probe: with the late chunk, which holds the read-backs. */
  private readback: ViewReadback | null = null;
  private readonly stillFrame: StillFrameScheduler;
  private variant: ShaderVariant;
  /** The left side's variant while comparing, else null. */
  private compareVariant: ShaderVariant | null = null;
  private readonly work = new PendingWork();
  private readonly frames = new FrameLoop({
    // a stand-in, a pass loading, or an empty frame while programs link (a composite): what they wait for asks again
    held: () =>
      holdsStandIn({
        triangleCount: this.meshes.info?.triangleCount ?? null,
        softwareRasteriser: this.softwareRasteriser,
        busy: this.work.busy,
        drawnKey: this.variant.key,
        wantedKey: () => shaderVariant(this.settings).key,
      }) ||
      (!this.lateChunk.modules && this.needsLate()) ||
      (!this.mesh.visible && this.earlyPrograms?.linking === true),
    draw: () => {
      const start = performance.now();
      this.earlyPrograms?.drawPending();
      this.draw();
      this.startupMarks.frameDrawn(start, this.lateChunk.modules !== null, this.variant.key, this.mesh.visible);
      this.stillFrame.frameDrawn();
    },
    drawn: () => this.events.emit('rendered', false),
  });
  private readonly startupMarks = new StartupMarks();
  private earlyPrograms: EarlyPrograms | null = null;
  /** Whether the context draws in software (see standIn.ts). */
  private readonly softwareRasteriser: boolean;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    initial: Settings,
    context?: WebGL2RenderingContext, // the canvas's, opened and checked by the caller (openViewerContext); else three opens one
  ) {
    this.settings = { ...initial };
    this.variant = shaderVariant(this.settings);
    this.renderer = new THREE.WebGLRenderer({ canvas, context, antialias: true, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    performance.mark('shading: renderer created');
    this.softwareRasteriser = /swiftshader|llvmpipe|softpipe|software/i.test(this.rendererName());
    this.mesh.visible = false;
    this.mesh.frustumCulled = false;
    this.cameraRig = new CameraRig(this.camera, canvas, (view) => {
      this.settings = { ...this.settings, ...view };
      this.events.emit('settingsChanged', this.get(), true);
      this.requestRender();
    });
    this.view = new ViewRenderer(this.renderer, this.camera, this.mesh, this.materials, () => this.lateChunk.loaded);
    this.stopWatchingEarlyPress = watchEarlyPress(canvas, () => void this.lateChunk.load());
    this.stillFrame = new StillFrameScheduler(
      () => this.drawStill(),
      () => this.work.busy,
    );
    this.resizeObserver.observe(canvas);
    // three re-creates its GL state on restore; our own GPU objects are rebuilt on demand.
    this.context = new ContextKeeper(this.renderer, canvas, {
      lost: () => {
        this.stillFrame.changed();
        this.view.contextLost();
      },
      lostInView: () =>
        this.events.emit('error', 'The graphics context was lost (GPU reset or too many pages using WebGL). Waiting for it to come back…'),
      restored: () => {
        this.events.emit('progress', '', null);
        this.applyAll();
      },
      nextFrame: () => this.frames.next(),
    });
    this.resize();
    this.applyAll();
    this.work.track(this.preparation.builtin());
    this.earlyPrograms = compileEarly(
      this.renderer,
      this.camera,
      this.materials,
      firstFrameVariants(this.settings),
      () => this.context.lost,
      () => this.requestRender(),
    );
    // what the first requested frame did not need comes once it is drawn
    void this.ready().then(() => window.setTimeout(() => void this.lateChunk.load().catch(() => undefined), 0));
  }

  private attachControls(Controls: typeof OrbitControls): void {
    this.stillFrame.watch(this.cameraRig.attachControls(Controls, this.settings, this.worldRadius()));
    const press = this.stopWatchingEarlyPress();
    if (press) this.canvas.dispatchEvent(new PointerEvent('pointerdown', press));
  }

  /**
   * Whether the shown state needs the late chunk to be drawn: a pass (the depth gradient,
   * the difference view) or shader chunks beyond the default scene's (shaderSource.ts).
   */
  private needsLate(): boolean {
    if (this.settings.compare === 'difference') return true;
    return this.shownVariants().some((v) => v.depthGradientPass || !this.materials.canMake(v));
  }

  on<K extends keyof AppEvents>(event: K, listener: AppEvents[K]): () => void {
    return this.events.on(event, listener);
  }

  get(): Settings {
    return { ...this.settings, left: { ...this.settings.left } };
  }

  /** Applies a validated patch; resolves once its effect has been drawn. */
  async set(patch: Partial<Settings>): Promise<void> {
    const previous = this.settings;
    this.settings = applyPatch(previous, patch);
    const preparing = this.preparation.forChange(previous, this.settings);
    if (preparing) this.work.track(preparing);
    this.applyAll(); // starts any smoothing a new sigma needs
    this.events.emit('settingsChanged', this.get(), false);
    await this.ready();
  }

  /** Opens a v=1 link: its widths in edge lengths become settings once its model is shown. */
  convertLegacyLink(conversion: Promise<LegacyLinkConversion>): void {
    this.preparation.legacyLink = conversion;
  }

  /** Shows the settings' built-in model again, in place of a loaded file. */
  async showBuiltinModel(): Promise<void> {
    this.work.track(this.preparation.builtin());
    await this.ready();
  }

  /** Resolves when no geometry work is pending and the current state has been drawn. */
  async ready(): Promise<void> {
    await this.work.settled();
    await this.context.settled();
    await this.frames.next();
  }

  /** An embed scrolled out of view gives its context back, and asks for one when shown (ContextKeeper). */
  setOnScreen(visible: boolean): void {
    this.context.setOnScreen(visible);
  }

  /** A PNG of exactly what the current state draws (no late chunk needed). */
  async snapshot(): Promise<string> {
    await this.ready();
    await this.context.drawable();
    this.draw();
    const picture = this.canvas.toDataURL('image/png');
    this.context.giveBackIfHidden(); // asked for while out of view
    return picture;
  }

  /**
   * Float read-back of the current view: colour, curvature, object position, or the
   * triangle each pixel shows (ViewReadback.measure).
   */
  measure(kind: Measurement, width?: number, height?: number, options: { analyticCurvature?: boolean } = {}): Promise<FloatImage> {
    return this.readbacks().then((readback) => readback.measure(kind, width, height, options));
  }

  /** The pixel probe at a canvas point, in CSS pixels from the top left (ViewReadback.probe). */
  probe(x: number, y: number): Promise<ProbeReading | null> {
    return this.readbacks().then((readback) => readback.probe(x, y));
  }

  private async readbacks(): Promise<ViewReadback> {
    const late = await this.lateChunk.load();
    const { renderer, camera, mesh, view, meshes, materials, variants, context, preparation } = this;
    this.readback ??= new late.ViewReadback(
      { renderer, camera, mesh, view, meshes, materials, variants, context, preparation },
      {
        settings: () => this.settings,
        shownVariants: () => this.shownVariants(),
        ready: () => this.ready(),
        draw: () => this.draw(),
        requestRender: () => this.requestRender(),
      },
    );
    return this.readback;
  }

  /** What exists on the GPU now: renderer.info counts and the mesh's vertex attributes. */
  resources(): GpuResources {
    return this.view.resources();
  }

  /** Worker cost of the last per-vertex K(n) (vertex estimators), or NaN. */
  vertexCurvatureCost(): number {
    return this.meshes.shadingCurvatureMilliseconds;
  }

  /** Draws the current state at once (for frame timing); returns after issuing the GL calls. */
  drawNow(): void {
    this.draw();
    this.stillFrame.frameDrawn(); // no still frame between timed frames
  }

  /**
   * Shows a mesh from outside (a file, a URL). On failure the current model stays and an
   * error event says why; the promise rejects with the same message.
   */
  async loadTriangles(label: string, positions: Float32Array, indices: Uint32Array | null): Promise<void> {
    const work = this.preparation.triangles(label, positions, indices);
    this.work.track(work.catch(() => undefined));
    await work;
    await this.ready();
  }

  /** Facts about the loaded mesh, for the UI and tests. */
  modelInfo(): ModelInfo | null {
    return this.meshes.modelInfo();
  }

  requestRender(): void {
    this.stillFrame.changed();
    this.frames.request();
  }

  /** The canvas shows the supersampled still frame of the current state. */
  showingStillFrame(): boolean {
    return this.stillFrame.shown;
  }

  /** Frees all the viewer made (GPU objects, Worker, controls, observers); pending ready()s resolve. The canvas stays. */
  dispose(): void {
    this.frames.stop();
    this.stillFrame.dispose();
    this.resizeObserver.disconnect();
    this.stopWatchingEarlyPress();
    this.cameraRig.dispose();
    this.view.dispose();
    this.materials.dispose();
    this.mesh.geometry.dispose();
    this.context.dispose();
    this.worker.dispose();
    this.renderer.dispose();
  }

  /** The view as drawn now at `scale` x the CSS size; with `patch`, as those settings would draw it (a figure's cells). */
  captureImage(scale: number, patch?: Partial<Settings>): Promise<CapturedImage> {
    return this.readbacks().then((readback) => (patch ? readback.captureWith(patch, scale) : readback.capture(scale)));
  }

  /** The canvas's size in CSS pixels (what an export's scale multiplies). */
  canvasSize(): { width: number; height: number } {
    const css = this.renderer.getSize(new THREE.Vector2());
    return { width: css.x, height: css.y };
  }

  /** The GPU as WebGL names it (unmasked where the browser allows), for exported metadata. */
  rendererName(): string {
    const gl = this.renderer.getContext();
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  }

  /**
   * The still frame: the current state drawn by draw() into a target twice the canvas's
   * size, box-filtered onto it. Not for the seed estimator and the peer methods, whose
   * pictures depend on the pixel size. False when not drawn (the 1x frame then stays).
   */
  private drawStill(): boolean {
    if (this.context.lost || this.shownVariants().some((v) => v.pixelSized)) return false;
    if (!this.lateChunk.modules) {
      // its pass comes with the late chunk: rest starts over once it is here
      void this.lateChunk.load().then(
        () => this.stillFrame.retry(),
        () => undefined,
      );
      return false;
    }
    if (!this.view.drawSupersampled(() => this.draw())) return false;
    this.events.emit('rendered', true);
    return true;
  }

  private draw(): void {
    if (this.context.lost || (!this.lateChunk.modules && this.needsLate())) return; // a pass loading: applyAll asked for the frame
    this.view.draw({ settings: this.settings, variant: this.variant, compareVariant: this.compareVariant });
  }

  private shownVariants(): ShaderVariant[] {
    return this.compareVariant ? [this.variant, this.compareVariant] : [this.variant];
  }

  /** Pushes the whole state into three.js objects: variants, attributes, transforms, camera (each draw writes the uniforms). */
  private applyAll(): void {
    const s = this.settings;
    ({ variant: this.variant, compareVariant: this.compareVariant } = this.variants.shown(s));
    this.meshes.attach(this.shownVariants(), s);
    this.view.place(s, this.meshes.info);
    this.cameraRig.apply(s, this.worldRadius());
    if (!this.lateChunk.modules && this.needsLate())
      this.work.track(
        this.lateChunk.load().then(
          () => this.requestRender(),
          () => undefined,
        ),
      );
    this.requestRender();
  }

  private worldRadius(): number {
    return (this.meshes.info?.radius ?? 1) * this.settings.modelScale;
  }

  private resize(): void {
    const width = Math.max(1, this.canvas.clientWidth);
    const height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.cameraRig.resize(width, height);
    this.requestRender();
  }
}
