/**
 * The viewer: one mesh, one camera, one directional light, drawn with the shading
 * material of the current mode. It owns the Settings and renders on demand: a frame is
 * drawn only when something changed.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Settings } from '../settings/Settings.ts';
import { plainCounterpart, type ModeId } from '../settings/modes.ts';
import { applyPatch } from '../settings/validateSettings.ts';
import { ShadingMaterials, hexToVector } from '../render/ShadingMaterials.ts';
import { shaderVariant, type Measurement } from '../render/shaderVariant.ts';
import { viewSpaceLightDirection } from '../render/lightDirection.ts';
import { renderToFloatImage, type FloatImage } from '../render/FloatReadback.ts';
import { DepthGradientPass } from '../render/DepthGradientPass.ts';
import type { ShaderVariant } from '../render/shaderVariant.ts';
import { GeometryWorkerClient, SupersededError } from './GeometryWorkerClient.ts';
import { fitCaptureSize, type CapturedImage } from '../export/captureSize.ts';
import type { PreparedGeometry } from '../workers/geometryProtocol.ts';

const FIELD_OF_VIEW_DEGREES = 35;

export interface AppEvents {
  /** Settings changed (by any source). `fromView` is true for orbiting, which should not echo back. */
  settingsChanged: (settings: Settings, fromView: boolean) => void;
  /** Long work started, progressed or ended (fraction null = done). */
  progress: (label: string, fraction: number | null) => void;
  /** Something the user must be told about; the app keeps what it had. */
  error: (message: string) => void;
  /** A frame was drawn. */
  rendered: () => void;
}

type Listeners = { [K in keyof AppEvents]: Set<AppEvents[K]> };

export class ShadingApp {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera = new THREE.PerspectiveCamera(FIELD_OF_VIEW_DEGREES, 1, 0.1, 100);
  private readonly scene = new THREE.Scene();
  private readonly controls: OrbitControls;
  private readonly materials = new ShadingMaterials();
  private readonly worker = new GeometryWorkerClient();
  private readonly mesh = new THREE.Mesh(new THREE.BufferGeometry(), undefined);
  private readonly listeners: Listeners = { settingsChanged: new Set(), progress: new Set(), error: new Set(), rendered: new Set() };

  private settings: Settings;
  private geometryInfo: PreparedGeometry | null = null;
  private smoothedNormals: Float32Array | null = null;
  private smoothedSigma = NaN;
  /** Per-vertex curvature of the current mesh, computed in the Worker on first need. */
  private vertexCurvature: Float32Array | null = null;
  private vertexCurvatureMilliseconds = NaN;
  private vertexCurvatureRequested = false;
  private depthGradientPass: DepthGradientPass | null = null;
  private variant: ShaderVariant;
  /** The left side's variant while comparing, else null. */
  private compareVariant: ShaderVariant | null = null;
  private pendingWork = new Set<Promise<unknown>>();
  private frameRequested = false;
  private frameWaiters: (() => void)[] = [];
  private applyingCamera = false;
  private contextLost = false;

  constructor(private readonly canvas: HTMLCanvasElement, initial: Settings) {
    this.settings = { ...initial };
    this.variant = shaderVariant(this.settings);
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.mesh.visible = false;
    this.mesh.frustumCulled = false;
    this.scene.add(this.mesh);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enablePan = false;
    // Keep elevation inside the settings' range of +-89 degrees.
    this.controls.minPolarAngle = THREE.MathUtils.degToRad(1);
    this.controls.maxPolarAngle = THREE.MathUtils.degToRad(179);
    this.controls.addEventListener('change', () => this.onOrbit());
    new ResizeObserver(() => this.resize()).observe(canvas);
    // three re-creates its GL state on restore; our own GPU objects are rebuilt on demand.
    canvas.addEventListener('webglcontextlost', () => {
      this.contextLost = true;
      this.emit('error', 'The graphics context was lost (GPU reset or too many pages using WebGL). Waiting for it to come back…');
    });
    canvas.addEventListener('webglcontextrestored', () => {
      this.contextLost = false;
      this.depthGradientPass = null; // its target died with the context
      this.emit('progress', '', null);
      this.applyAll();
    });
    this.resize();
    this.applyAll();
    this.track(this.loadModel());
  }

  on<K extends keyof AppEvents>(event: K, listener: AppEvents[K]): () => void {
    this.listeners[event].add(listener);
    return () => this.listeners[event].delete(listener);
  }

  get(): Settings {
    return { ...this.settings };
  }

  /** Applies a validated patch; resolves once its effect has been drawn. */
  async set(patch: Partial<Settings>): Promise<void> {
    const previous = this.settings;
    this.settings = applyPatch(previous, patch);
    const changed = (key: keyof Settings) => previous[key] !== this.settings[key];
    if (changed('model') || (changed('tessellation') && isAnalytic(this.settings.model))) this.track(this.loadModel());
    else if (changed('sigma')) this.track(this.resmooth());
    this.applyAll();
    this.emit('settingsChanged', this.get(), false);
    await this.ready();
  }

  /** Resolves when no geometry work is pending and the current state has been drawn. */
  async ready(): Promise<void> {
    while (this.pendingWork.size > 0) await Promise.allSettled([...this.pendingWork]);
    await this.nextFrame();
  }

  /** A PNG of exactly what the current state draws. */
  async snapshot(): Promise<string> {
    await this.ready();
    this.draw();
    return this.canvas.toDataURL('image/png');
  }

  /** Float read-back of the current view, as colour or as curvature. */
  async measure(kind: Measurement, width?: number, height?: number): Promise<FloatImage> {
    await this.ready();
    const size = this.renderer.getDrawingBufferSize(new THREE.Vector2());
    const [targetWidth, targetHeight] = [width ?? size.x, height ?? size.y];
    const previous = this.mesh.material;
    const variant = this.effectiveVariant(kind);
    try {
      this.updateLight();
      this.renderDepthGradientPass(variant, targetWidth, targetHeight);
      this.mesh.material = this.materials.material(variant);
      return renderToFloatImage(this.renderer, this.scene, this.camera, targetWidth, targetHeight);
    } finally {
      this.mesh.material = previous;
    }
  }

  /** What exists on the GPU now: renderer.info counts and the mesh's vertex attributes. */
  resources(): { geometries: number; textures: number; programs: number; attributes: string[]; depthGradientPass: boolean } {
    const info = this.renderer.info;
    return {
      geometries: info.memory.geometries,
      textures: info.memory.textures,
      programs: info.programs?.length ?? 0,
      attributes: Object.keys(this.mesh.geometry.attributes).sort(),
      depthGradientPass: this.depthGradientPass !== null,
    };
  }

  /** CPU cost of the last per-vertex curvature computation (vertex estimator), or NaN. */
  vertexCurvatureCost(): number {
    return this.vertexCurvatureMilliseconds;
  }

  /** Draws the current state at once (for frame timing); returns after issuing the GL calls. */
  drawNow(): void {
    this.draw();
  }

  /**
   * Shows a mesh from outside (a file, a URL). On failure the current model stays and an
   * error event says why; the promise rejects with the same message.
   */
  async loadTriangles(label: string, positions: Float32Array, indices: Uint32Array | null): Promise<void> {
    const sigma = this.settings.sigma;
    const work = (async () => {
      this.emit('progress', `Preparing ${label}`, 0);
      try {
        const geometry = await this.worker.prepareTriangles(positions, indices, sigma, (stage, fraction) => this.emit('progress', `${label}: ${stage}`, fraction));
        this.useGeometry(geometry, sigma);
      } catch (error) {
        if (error instanceof SupersededError) return;
        const message = `Could not prepare ${label}: ${messageOf(error)}`;
        this.emit('error', message);
        throw new Error(message);
      } finally {
        this.emit('progress', '', null);
      }
    })();
    this.track(work.catch(() => undefined));
    await work;
    await this.ready();
  }

  /** Facts about the loaded mesh, for the UI and tests. */
  modelInfo(): { vertexCount: number; triangleCount: number; radius: number; meanEdgeLength: number; prepareMilliseconds: number } | null {
    if (!this.geometryInfo) return null;
    const { vertexCount, triangleCount, radius, meanEdgeLength, prepareMilliseconds } = this.geometryInfo;
    return { vertexCount, triangleCount, radius, meanEdgeLength, prepareMilliseconds };
  }

  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      this.draw();
      const waiters = this.frameWaiters;
      this.frameWaiters = [];
      for (const resolve of waiters) resolve();
      this.emit('rendered');
    });
  }

  /**
   * The view as drawn now (comparison included) at `scale` x the drawing buffer, copied
   * into a 2D canvas. The drawing buffer is enlarged, drawn once, copied and restored and
   * redrawn in one task, so the page never shows the large frame and no frame is queued.
   * Sizes beyond the GPU's limits or the pixel budget are reduced (fitCaptureSize).
   */
  async captureImage(scale: number): Promise<CapturedImage> {
    await this.ready();
    if (this.contextLost) throw new Error('the graphics context is lost; export again once the picture is back');
    const renderer = this.renderer;
    const gl = renderer.getContext();
    const css = renderer.getSize(new THREE.Vector2());
    const ratio = renderer.getPixelRatio();
    const base = renderer.getDrawingBufferSize(new THREE.Vector2());
    const viewportDims = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
    const fitted = fitCaptureSize({ width: base.x, height: base.y }, scale, {
      maxRenderbufferSize: gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number,
      maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE) as number,
      maxViewportDims: [viewportDims[0], viewportDims[1]],
    });
    const copy = document.createElement('canvas');
    try {
      // pixel ratio 1 over a "CSS" size of the target: draw() and drawComparison() work in those units
      renderer.setDrawingBufferSize(fitted.width, fitted.height, 1);
      // the browser may give a smaller drawing buffer than asked (its own canvas limit)
      if (gl.drawingBufferWidth !== fitted.width || gl.drawingBufferHeight !== fitted.height) {
        Object.assign(fitted, { width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, limitedBy: "the browser's largest WebGL canvas" });
        renderer.setDrawingBufferSize(fitted.width, fitted.height, 1);
      }
      copy.width = fitted.width;
      copy.height = fitted.height;
      this.draw();
      const context = copy.getContext('2d');
      if (!context) throw new Error('this browser could not create a 2D canvas for the export');
      context.drawImage(this.canvas, 0, 0);
    } finally {
      renderer.setDrawingBufferSize(css.x, css.y, ratio);
      this.draw();
    }
    return { ...fitted, canvas: copy };
  }

  private nextFrame(): Promise<void> {
    return new Promise((resolve) => {
      this.frameWaiters.push(resolve);
      this.requestRender();
    });
  }

  private draw(): void {
    if (this.contextLost) return;
    this.updateLight();
    const size = this.renderer.getDrawingBufferSize(new THREE.Vector2());
    if (!this.compareVariant) {
      this.renderDepthGradientPass(this.variant, size.x, size.y);
      this.mesh.material = this.materials.material(this.variant);
      this.renderer.render(this.scene, this.camera);
      return;
    }
    this.drawComparison(this.compareVariant, this.variant);
  }

  /**
   * Two sides, one camera and light. split: the full view drawn twice, each clipped to its
   * side of the divider. side-by-side: each side gets half the width and its own viewport.
   */
  private drawComparison(left: ShaderVariant, right: ShaderVariant): void {
    const renderer = this.renderer;
    const css = renderer.getSize(new THREE.Vector2());
    const ratio = renderer.getPixelRatio();
    const split = this.settings.compare === 'split';
    const divider = Math.round(css.x * (split ? this.settings.splitPosition : 0.5));
    const sides: [ShaderVariant, number, number][] = [
      [left, 0, divider],
      [right, divider, css.x],
    ];
    const aspect = this.camera.aspect;
    renderer.setScissorTest(true);
    try {
      for (const [variant, x0, x1] of sides) {
        const viewport = split ? [0, 0, css.x, css.y] : [x0, 0, x1 - x0, css.y];
        this.camera.aspect = viewport[2] / viewport[3];
        // a side narrower than tall would cut the model: widen the view to fit the width
        this.camera.zoom = Math.min(1, this.camera.aspect);
        this.camera.updateProjectionMatrix();
        renderer.setViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        renderer.setScissor(x0, 0, x1 - x0, css.y);
        const devicePixels = viewport.map((v) => Math.round(v * ratio)) as [number, number, number, number];
        this.renderDepthGradientPass(variant, Math.round(css.x * ratio), Math.round(css.y * ratio), devicePixels);
        this.mesh.material = this.materials.material(variant);
        renderer.render(this.scene, this.camera);
      }
    } finally {
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, css.x, css.y);
      this.camera.aspect = aspect;
      this.camera.zoom = 1;
      this.camera.updateProjectionMatrix();
    }
  }

  /** Pass 1 of the hessian estimator, only while a variant needs it. */
  private renderDepthGradientPass(variant: ShaderVariant, width: number, height: number, viewport?: [number, number, number, number]): void {
    if (!variant.depthGradientPass) {
      // still in use by the other side of a comparison
      if (this.compareVariant?.depthGradientPass || this.variant.depthGradientPass) return;
      this.depthGradientPass?.dispose();
      this.depthGradientPass = null;
      this.materials.uniforms.depthGradientMap.value = null;
      return;
    }
    this.depthGradientPass ??= new DepthGradientPass(this.renderer);
    const main = this.mesh.material;
    this.mesh.material = this.materials.material(variant.depthGradientPass);
    try {
      this.depthGradientPass.render(this.scene, this.camera, width, height, this.materials.uniforms, viewport);
    } finally {
      this.mesh.material = main;
    }
  }

  /** The variant to draw: the vertex estimator falls back to the shape operator until its data arrive. */
  private effectiveVariant(measurement?: Measurement, mode: ModeId = this.settings.mode): ShaderVariant {
    const wanted = shaderVariant({ ...this.settings, mode }, measurement);
    if (wanted.needsVertexCurvature && !this.vertexCurvature) {
      this.requestVertexCurvature();
      return shaderVariant({ ...this.settings, mode, curvatureMethod: 'shape-operator' }, measurement);
    }
    return wanted;
  }

  private requestVertexCurvature(): void {
    if (this.vertexCurvatureRequested || !this.geometryInfo) return;
    this.vertexCurvatureRequested = true;
    this.track(
      (async () => {
        try {
          const { curvature, milliseconds } = await this.worker.vertexCurvature();
          this.vertexCurvature = curvature;
          this.vertexCurvatureMilliseconds = milliseconds;
          this.applyAll();
        } catch (error) {
          this.vertexCurvatureRequested = false;
          if (!(error instanceof SupersededError)) this.emit('error', `Could not compute the vertex curvature: ${messageOf(error)}`);
        }
      })(),
    );
  }

  /**
   * Gives the mesh exactly the optional attributes the variant reads (smoothed normal,
   * vertex curvature). A change builds a new BufferGeometry over the same arrays and
   * disposes the old one, which frees its GPU buffers.
   */
  private syncAttributes(variants: ShaderVariant[]): void {
    if (!this.geometryInfo) return;
    const wanted: Record<string, Float32Array | null> = {
      smoothNormal: variants.some((v) => v.needsSmoothedNormal) ? this.smoothedNormals : null,
      vertexCurvature: variants.some((v) => v.needsVertexCurvature) ? this.vertexCurvature : null,
    };
    const current = this.mesh.geometry;
    const same = Object.entries(wanted).every(([name, array]) => (current.getAttribute(name)?.array ?? null) === array);
    if (same && current.index) return;
    const geometry = new THREE.BufferGeometry();
    geometry.setIndex(current.index ?? new THREE.BufferAttribute(this.geometryInfo.indices, 1));
    geometry.setAttribute('position', current.getAttribute('position') ?? new THREE.BufferAttribute(this.geometryInfo.positions, 3));
    geometry.setAttribute('normal', current.getAttribute('normal') ?? new THREE.BufferAttribute(this.geometryInfo.shadingNormals, 3));
    for (const [name, array] of Object.entries(wanted)) {
      if (!array) continue;
      const existing = current.getAttribute(name);
      geometry.setAttribute(name, existing?.array === array ? existing : new THREE.BufferAttribute(array, name === 'vertexCurvature' ? 1 : 3));
    }
    current.dispose();
    this.mesh.geometry = geometry;
  }

  private track(work: Promise<unknown>): void {
    const tracked = work.finally(() => this.pendingWork.delete(tracked));
    this.pendingWork.add(tracked);
  }

  private emit<K extends keyof AppEvents>(event: K, ...args: Parameters<AppEvents[K]>): void {
    for (const listener of this.listeners[event]) (listener as (...a: Parameters<AppEvents[K]>) => void)(...args);
  }

  private async loadModel(): Promise<void> {
    const { model, sigma, tessellation } = this.settings;
    this.emit('progress', `Preparing ${model}`, 0);
    try {
      const geometry = await this.worker.prepareBuiltin(model, tessellation, sigma, (stage, fraction) => this.emit('progress', `${model}: ${stage}`, fraction));
      this.useGeometry(geometry, sigma);
    } catch (error) {
      if (!(error instanceof SupersededError)) this.emit('error', `Could not prepare model "${model}": ${messageOf(error)}`);
    } finally {
      this.emit('progress', '', null);
    }
  }

  private async resmooth(): Promise<void> {
    if (!this.geometryInfo) return;
    const sigma = this.settings.sigma;
    this.emit('progress', 'Smoothing normals', 0);
    try {
      this.smoothedNormals = await this.worker.smooth(sigma);
      this.smoothedSigma = sigma;
      this.applyAll();
    } catch (error) {
      if (!(error instanceof SupersededError)) this.emit('error', `Could not smooth the normals: ${messageOf(error)}`);
    } finally {
      this.emit('progress', '', null);
    }
  }

  private useGeometry(prepared: PreparedGeometry, sigma: number): void {
    this.mesh.geometry.dispose();
    this.mesh.geometry = new THREE.BufferGeometry(); // syncAttributes fills it
    this.mesh.visible = true;
    this.geometryInfo = prepared;
    this.smoothedNormals = prepared.smoothedNormals;
    this.smoothedSigma = sigma;
    this.vertexCurvature = null;
    this.vertexCurvatureMilliseconds = NaN;
    this.vertexCurvatureRequested = false;
    this.applyAll();
    // sigma may have moved while the model was being prepared
    if (this.settings.sigma !== this.smoothedSigma) this.track(this.resmooth());
  }

  /** Pushes the whole state into three.js objects: uniforms, variant, transforms, camera. */
  private applyAll(): void {
    const s = this.settings;
    this.materials.update(s);
    this.variant = this.effectiveVariant();
    this.compareVariant = s.compare === 'off' ? null : this.effectiveVariant(undefined, s.compareLeftMode === 'auto' ? plainCounterpart(s.mode) : s.compareLeftMode);
    this.syncAttributes(this.compareVariant ? [this.variant, this.compareVariant] : [this.variant]);
    this.mesh.material = this.materials.material(this.variant);
    this.renderer.setClearColor(new THREE.Color().setRGB(...hexToVector(s.background).toArray(), THREE.SRGBColorSpace), 1);
    if (this.geometryInfo) {
      const [cx, cy, cz] = this.geometryInfo.center;
      this.mesh.scale.setScalar(s.modelScale);
      this.mesh.position.set(-cx, -cy, -cz).multiplyScalar(s.modelScale);
      this.materials.uniforms.modelRadius.value = this.geometryInfo.radius * s.modelScale;
    }
    this.applyCamera();
    this.requestRender();
  }

  private worldRadius(): number {
    return (this.geometryInfo?.radius ?? 1) * this.settings.modelScale;
  }

  private applyCamera(): void {
    const s = this.settings;
    const radius = this.worldRadius();
    const distance = s.cameraDistance * radius;
    const azimuth = THREE.MathUtils.degToRad(s.cameraAzimuth);
    const elevation = THREE.MathUtils.degToRad(s.cameraElevation);
    this.applyingCamera = true;
    this.controls.target.set(0, 0, 0);
    this.camera.position.set(Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.cos(azimuth)).multiplyScalar(distance);
    this.controls.minDistance = 1.05 * radius;
    this.controls.maxDistance = 100 * radius;
    this.updateClipPlanes(distance, radius);
    this.controls.update();
    this.applyingCamera = false;
  }

  /** Near and far hug the model's bounding sphere, for depth precision at any scale. */
  private updateClipPlanes(distance: number, radius: number): void {
    this.camera.near = Math.max(distance - 1.01 * radius, 0.01 * radius);
    this.camera.far = distance + 1.01 * radius;
    this.camera.updateProjectionMatrix();
  }

  private onOrbit(): void {
    if (this.applyingCamera) return;
    const radius = this.worldRadius();
    const offset = this.camera.position.clone().sub(this.controls.target);
    const distance = offset.length();
    this.settings = {
      ...this.settings,
      cameraDistance: roundTo(distance / radius, 1e-4),
      cameraAzimuth: roundTo(THREE.MathUtils.radToDeg(Math.atan2(offset.x, offset.z)), 1e-2),
      cameraElevation: roundTo(THREE.MathUtils.radToDeg(Math.asin(THREE.MathUtils.clamp(offset.y / distance, -1, 1))), 1e-2),
    };
    this.updateClipPlanes(distance, radius);
    this.emit('settingsChanged', this.get(), true);
    this.requestRender();
  }

  private updateLight(): void {
    const s = this.settings;
    this.camera.updateMatrixWorld();
    viewSpaceLightDirection(s.lightAzimuth, s.lightElevation, s.lightFollowsCamera, this.camera, this.materials.uniforms.lightDirection.value);
  }

  private resize(): void {
    const width = Math.max(1, this.canvas.clientWidth);
    const height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }
}

function isAnalytic(model: Settings['model']): boolean {
  return model !== 'bumpy' && model !== 'bunny';
}

/** Short values for links; the camera itself is not snapped. */
function roundTo(value: number, step: number): number {
  return Math.round(value / step) * step;
}

function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
