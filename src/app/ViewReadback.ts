/**
 * Reading the view back, drawn off screen with the variant of a measurement: a float image
 * of colour, curvature, object position or triangle ids (tests, the report, the stability
 * harness), and the pixel probe's values at one canvas point, for the comparison side that
 * point shows. A read-back sets the mesh up as any draw does (ViewRenderer.prepareMesh), so
 * nothing is put back after it but the attributes only it needed.
 * Part of the late chunk (lateModules.ts), as the read-backs are.
 */
import * as THREE from 'three';
import type { Settings } from '../settings/Settings.ts';
import { sideSettings } from '../settings/compareSides.ts';
import { shaderVariant, type Measurement, type ShaderVariant } from '../render/shaderVariant.ts';
import type { ShadingMaterials } from '../render/ShadingMaterials.ts';
import type { ViewRenderer } from '../render/ViewRenderer.ts';
import { renderFloatPixel, renderToFloatImage, type FloatImage } from '../render/FloatReadback.ts';
import { renderTriangleIdImage } from '../render/triangleIdImage.ts';
import type { CapturedImage } from '../export/captureSize.ts';
import { captureDrawing } from '../export/captureDrawing.ts';
import type { ContextKeeper } from './ContextKeeper.ts';
import type { MeshPreparation } from './MeshPreparation.ts';
import { SupersededError } from '../workers/GeometryWorkerClient.ts';
import type { MeshResources } from './MeshResources.ts';
import type { VariantChooser } from './VariantChooser.ts';
import { probeReadingFrom, type ProbeReading } from './probeReading.ts';
import { sameSmoothing, smoothingOf } from '../settings/smoothing.ts';

/** What a read-back asks of the app. */
export interface ReadbackHost {
  settings(): Settings;
  /** The variants on screen (their attributes stay on the mesh). */
  shownVariants(): ShaderVariant[];
  ready(): Promise<void>;
  /** Draws the current state into the canvas (or the bound target) now. */
  draw(): void;
  requestRender(): void;
}

export interface ReadbackParts {
  renderer: THREE.WebGLRenderer;
  camera: THREE.PerspectiveCamera;
  mesh: THREE.Mesh;
  view: ViewRenderer;
  meshes: MeshResources;
  materials: ShadingMaterials;
  variants: VariantChooser;
  context: ContextKeeper;
  /** Knows the test surface shown, for its closed-form curvature. */
  preparation: MeshPreparation;
}

export class ViewReadback {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly camera: THREE.PerspectiveCamera;
  private readonly mesh: THREE.Mesh;
  private readonly view: ViewRenderer;
  private readonly meshes: MeshResources;
  private readonly materials: ShadingMaterials;
  private readonly variants: VariantChooser;
  private readonly context: ContextKeeper;
  private readonly preparation: MeshPreparation;

  constructor(
    parts: ReadbackParts,
    private readonly host: ReadbackHost,
  ) {
    ({
      renderer: this.renderer,
      camera: this.camera,
      mesh: this.mesh,
      view: this.view,
      meshes: this.meshes,
      materials: this.materials,
      variants: this.variants,
      context: this.context,
      preparation: this.preparation,
    } = parts);
  }

  /** The view as drawn now (comparison included) at `scale` x the canvas's CSS size (captureDrawing). */
  async capture(scale: number): Promise<CapturedImage> {
    await this.host.ready();
    await this.drawableForExport();
    return captureDrawing(this.renderer, scale, () => this.host.draw());
  }

  private async drawableForExport(): Promise<void> {
    await this.context.drawable();
    if (this.context.lost) throw new Error('the graphics context is lost; export again once the picture is back');
  }

  /**
   * The view as `patch` would draw it (a figure's cell: another mode), at `scale` x the
   * canvas's CSS size, without changing the app's settings: the camera, light and model are
   * the view's. The data the patch's variant needs (vertex curvatures, scale normals) are made first.
   */
  async captureWith(patch: Partial<Settings>, scale: number): Promise<CapturedImage> {
    await this.host.ready();
    const settings = { ...this.host.settings(), ...patch };
    if (settings.compare !== 'off') throw new Error('captureWith draws one view, not a comparison');
    // the view always asks for the smoothing of its sigma (VariantChooser.shown), so after ready() n_s is here
    const variant = await this.variants.whenReady(settings);
    await this.drawableForExport();
    const shown = this.host.shownVariants();
    try {
      this.meshes.attach([...shown, variant], this.host.settings());
      return captureDrawing(
        this.renderer,
        scale,
        () => this.view.draw({ settings, variant, compareVariant: null, viewShows: shown }),
        () => this.host.draw(),
      );
    } finally {
      this.meshes.attach(shown, this.host.settings());
    }
  }

  /**
   * Float read-back of the current view: colour, curvature, object position, or the
   * triangle each pixel shows. `analyticCurvature` (test surfaces only) shades with the
   * closed-form curvature in place of the selected estimator: the reference picture.
   */
  async measure(kind: Measurement, width?: number, height?: number, options: { analyticCurvature?: boolean } = {}): Promise<FloatImage> {
    await this.host.ready();
    await this.context.drawable();
    const size = this.renderer.getDrawingBufferSize(new THREE.Vector2());
    const [targetWidth, targetHeight] = [width ?? size.x, height ?? size.y];
    if (kind === 'triangle') {
      const source = this.meshes.info ?? { positions: new Float32Array(0), indices: new Uint32Array(0) };
      return renderTriangleIdImage(
        this.renderer,
        this.camera,
        this.mesh,
        source,
        this.materials.shared.modelRadius.value as number,
        targetWidth,
        targetHeight,
      );
    }
    const variant = options.analyticCurvature
      ? shaderVariant(this.host.settings(), kind, { analyticSurface: this.preparation.testSurface() })
      : await this.variants.whenReady(this.host.settings(), kind);
    const [settings, shown] = [this.host.settings(), this.host.shownVariants()];
    try {
      this.meshes.attach([...shown, variant], settings);
      this.view.updateLight(settings);
      this.view.prepareMesh('right', settings, variant, { shown, width: targetWidth, height: targetHeight });
      return renderToFloatImage(this.renderer, this.view.scene, this.camera, targetWidth, targetHeight);
    } finally {
      this.meshes.attach(shown, settings);
    }
  }

  /**
   * The pixel probe: n, n_s, n', curvature, delta, P and G at a canvas point (CSS pixels
   * from the top left), for the side of the comparison that point shows. Null outside the
   * canvas; `covered` is false on the background.
   */
  async probe(x: number, y: number): Promise<ProbeReading | null> {
    await this.host.ready();
    const css = this.renderer.getSize(new THREE.Vector2());
    if (!(x >= 0 && x < css.x && y >= 0 && y < css.y) || !this.meshes.info || this.context.lost) return null;
    const sideAt = () =>
      this.view.sideViews(this.host.settings()).find((v) => x >= v.x0 && x < v.x1) ?? this.view.sideViews(this.host.settings())[0];
    const leftSmoothing = smoothingOf(sideSettings(this.host.settings(), 'left'));
    const leftShown = this.meshes.smoothedNormals('left')?.smoothing;
    if (
      sideAt().side === 'left' &&
      !sameSmoothing(leftSmoothing, this.host.settings()) &&
      !(leftShown && sameSmoothing(leftShown, leftSmoothing))
    ) {
      // A plain left side has no buffer of its own, but its n_s is still that of its widths.
      // The probe's own channel never cancels the left side's smoothing.
      try {
        this.meshes.lendLeftSmoothing(
          leftSmoothing,
          await this.meshes.ensure({ kind: 'smoothedNormal', side: 'probe', smoothing: leftSmoothing }),
        );
      } catch (error) {
        if (error instanceof SupersededError) return null;
        throw error;
      }
    }
    const optionsAt = () => {
      const side = sideAt().side;
      const settings = sideSettings(this.host.settings(), side);
      const shown = this.meshes.smoothedNormals('left')?.smoothing;
      const ownSmoothing =
        side === 'left' && !sameSmoothing(settings, this.host.settings()) && shown !== undefined && sameSmoothing(shown, settings);
      return { settings, options: { leftSmoothedNormal: ownSmoothing, leftSide: side === 'left' } };
    };
    // the probe reads n_s, K(n) and K(n_s) even where the mode does not draw them
    const first = optionsAt();
    await this.variants.whenReady(first.settings, 'probe', first.options);
    // from here on nothing awaits: the side and its settings are those drawn now
    const view = sideAt();
    const { settings, options } = optionsAt();
    const variant = this.variants.now(settings, 'probe', options);
    const shown = this.host.shownVariants();
    const ratio = this.renderer.getPixelRatio();
    const size = this.renderer.getDrawingBufferSize(new THREE.Vector2());
    const viewport = view.viewport.map((v) => Math.round(v * ratio)) as [number, number, number, number];
    const pixel = { x: Math.min(size.x - 1, Math.floor(x * ratio)), y: Math.max(0, size.y - 1 - Math.floor(y * ratio)) };
    let values: Float32Array[];
    try {
      this.meshes.attach([...shown, variant], this.host.settings()); // a plain mode has no smoothed normals on the GPU
      const camera = this.view.sideCamera(view);
      this.view.updateLight(this.host.settings());
      this.view.prepareMesh(view.side, settings, variant, { shown, width: size.x, height: size.y, viewport, camera });
      values = renderFloatPixel(this.renderer, this.view.scene, camera, { width: size.x, height: size.y, viewport }, pixel, 5, (index) => {
        this.materials.shared.probeOutput.value = index; // only the probe's variants read it
      });
    } finally {
      this.meshes.attach(shown, this.host.settings());
      this.host.requestRender();
    }
    return probeReadingFrom(values, this.host.settings().compare === 'off' ? null : view.side, settings.mode);
  }
}
