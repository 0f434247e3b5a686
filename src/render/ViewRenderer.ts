/**
 * Draws the view into the canvas or the bound target: the mesh with the material of a
 * shader variant, or a comparison of two (split and side by side as two viewports, the
 * difference as two full-frame targets subtracted). The Hessian's and the peers' depth
 * gradient pass is drawn first where a variant reads it. The passes exist only while a
 * shown variant or view needs them; their classes come with the late chunk (`late`).
 */
import * as THREE from 'three';
import type { Settings } from '../settings/Settings.ts';
import { sideSettings, type CompareSide } from '../settings/compareSides.ts';
import { hexToVector, type ShadingMaterials } from './ShadingMaterials.ts';
import type { ShaderVariant } from './shaderVariant.ts';
import { viewSpaceLightDirection } from './lightDirection.ts';
import type { DepthGradientPass } from './DepthGradientPass.ts';
import type { DifferencePass } from './DifferencePass.ts';
import type { SupersamplePass } from './SupersamplePass.ts';
import { comparisonViews, type SideView } from './comparisonViews.ts';
import { upAxisRotation } from './upAxis.ts';

/** The passes of the late chunk (src/app/lateModules.ts), named here so that render/ imports nothing of app/. */
interface LateModules {
  SupersamplePass: typeof SupersamplePass;
  DepthGradientPass: typeof DepthGradientPass;
  DifferencePass: typeof DifferencePass;
}

/** A frame's content: the settings, the right side's (or only) variant, the left side's while comparing. */
export interface ViewRequest {
  settings: Settings;
  variant: ShaderVariant;
  compareVariant: ShaderVariant | null;
  /**
   * A read-back's draw of other settings (a figure cell): the variants the view shows, whose
   * passes it keeps. Without it the request is the view, and passes it does not use are freed.
   */
  viewShows?: readonly ShaderVariant[];
}

/** Where the depth-gradient pass of a mesh draw goes: its size, the viewport of a side, the side's camera. */
export interface DepthPassTarget {
  /** The variants on screen: the pass is freed once none of them reads it. */
  shown: readonly ShaderVariant[];
  width: number;
  height: number;
  viewport?: [number, number, number, number];
  camera?: THREE.PerspectiveCamera;
}

/** What exists on the GPU now: renderer.info counts, the mesh's vertex attributes, the passes alive. */
export interface GpuResources {
  geometries: number;
  textures: number;
  programs: number;
  attributes: string[];
  depthGradientPass: boolean;
  differencePass: boolean;
  supersamplePass: boolean;
}

export class ViewRenderer {
  readonly scene = new THREE.Scene();
  private depthGradientPass: DepthGradientPass | null = null;
  private differencePass: DifferencePass | null = null;
  /** The still frame's 2x2 target and filter. */
  private supersamplePass: SupersamplePass | null = null;
  /** sideCamera()'s, reused. */
  private readonly sideView = new THREE.PerspectiveCamera();

  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    private readonly camera: THREE.PerspectiveCamera,
    private readonly mesh: THREE.Mesh,
    private readonly materials: ShadingMaterials,
    /** The late chunk: every caller loaded it before a pass is drawn. */
    private readonly late: () => LateModules,
  ) {
    this.scene.add(mesh);
  }

  resources(): GpuResources {
    const info = this.renderer.info;
    return {
      geometries: info.memory.geometries,
      textures: info.memory.textures,
      programs: info.programs?.length ?? 0,
      attributes: Object.keys(this.mesh.geometry.attributes).sort(),
      depthGradientPass: this.depthGradientPass !== null,
      differencePass: this.differencePass !== null,
      supersamplePass: this.supersamplePass?.allocated ?? false,
    };
  }

  /** Frees the passes (the caller frees the mesh and the materials). */
  dispose(): void {
    this.depthGradientPass?.dispose();
    this.differencePass?.dispose();
    this.contextLost();
  }

  /**
   * The context was lost: the passes' targets died with it (made again when next drawn);
   * the still frame's is freed now, so that nothing touches the new context.
   */
  contextLost(): void {
    this.supersamplePass?.dispose();
    this.supersamplePass = null;
    this.depthGradientPass = null;
    this.differencePass = null;
  }

  /** `draw` into a target twice the canvas's size, box-filtered onto it; false when not drawn. */
  drawSupersampled(draw: () => void): boolean {
    // lost before its event has arrived (the app's flag is still false): its limits would read null
    if (this.renderer.getContext().isContextLost()) return false;
    this.supersamplePass ??= new (this.late().SupersamplePass)(this.renderer);
    return this.supersamplePass.render(draw);
  }

  draw(request: ViewRequest): void {
    const { settings, variant, compareVariant, viewShows } = request;
    this.updateLight(settings);
    const size = this.drawingSize();
    if (!viewShows) this.updateDifferencePass(settings.compare === 'difference');
    if (!compareVariant) {
      this.prepareMesh('right', settings, variant, { shown: [variant, ...(viewShows ?? [])], width: size.x, height: size.y });
      this.renderer.render(this.scene, this.camera);
      return;
    }
    if (this.differencePass) this.drawDifference(this.differencePass, request, size);
    else this.drawComparison(request);
  }

  /**
   * The background, and the mesh placed as world = R (scale (p - centre)), so that its
   * centre stays at the orbit's target whatever the up axis; the radii the shaders use.
   */
  place(settings: Settings, shown: { center: readonly number[]; radius: number } | null): void {
    this.renderer.setClearColor(new THREE.Color().setRGB(...hexToVector(settings.background).toArray(), THREE.SRGBColorSpace), 1);
    if (!shown) return;
    const [cx, cy, cz] = shown.center;
    upAxisRotation(settings.upAxis, this.mesh.quaternion);
    this.mesh.scale.setScalar(settings.modelScale);
    this.mesh.position.set(-cx, -cy, -cz).multiplyScalar(settings.modelScale).applyQuaternion(this.mesh.quaternion);
    this.materials.shared.modelRadius.value = shown.radius * settings.modelScale;
    this.materials.shared.objectRadius.value = shown.radius;
  }

  /** Where each side is drawn, in CSS pixels (comparisonViews). */
  sideViews(settings: Settings): SideView[] {
    const css = this.renderer.getSize(new THREE.Vector2());
    return comparisonViews(settings, css.x, css.y);
  }

  /**
   * The camera a side is drawn with: the view's, with the side's aspect, and zoomed out to
   * fit a half-width side narrower than tall (which would cut the model). A full-width view
   * (off, split, difference) is drawn as the plain view is. The view's camera is not changed.
   */
  sideCamera(view: { viewport: [number, number, number, number] }): THREE.PerspectiveCamera {
    const css = this.renderer.getSize(new THREE.Vector2());
    const camera = this.sideView.copy(this.camera);
    camera.aspect = view.viewport[2] / view.viewport[3];
    camera.zoom = view.viewport[2] < css.x ? Math.min(1, camera.aspect) : 1;
    camera.updateProjectionMatrix();
    return camera;
  }

  updateLight(settings: Settings): void {
    this.camera.updateMatrixWorld();
    viewSpaceLightDirection(
      settings.lightAzimuth,
      settings.lightElevation,
      settings.lightFollowsCamera,
      this.camera,
      this.materials.shared.lightDirection.value,
    );
  }

  /**
   * Sets the mesh up to be drawn on `side` as `settings` shade it with `variant`: the side's
   * uniforms, the depth-gradient pass first where the variant reads it, then its material.
   * Every draw and read-back sets all three, so nothing is put back afterwards.
   */
  prepareMesh(side: CompareSide, settings: Settings, variant: ShaderVariant, pass: DepthPassTarget): void {
    this.materials.update(settings, side);
    this.renderDepthGradientPass(side, variant, pass);
    this.mesh.material = this.materials.material(variant, side);
  }

  /**
   * Pass 1 of the Hessian estimator (and the peers' depth gradient), only while a variant
   * needs it: freed once none of the variants on screen reads it.
   */
  private renderDepthGradientPass(side: CompareSide, variant: ShaderVariant, pass: DepthPassTarget): void {
    if (!variant.depthGradientPass) {
      if (pass.shown.some((v) => v.depthGradientPass)) return; // still in use by the other side of a comparison
      this.depthGradientPass?.dispose();
      this.depthGradientPass = null;
      this.materials.shared.depthGradientMap.value = null;
      return;
    }
    this.depthGradientPass ??= new (this.late().DepthGradientPass)(this.renderer);
    this.mesh.material = this.materials.material(variant.depthGradientPass, side);
    this.depthGradientPass.render(this.scene, pass.camera ?? this.camera, pass.width, pass.height, this.materials.shared, pass.viewport);
  }

  /** Pixels of what draw() fills: the canvas, or the still frame's larger target. */
  private drawingSize(): THREE.Vector2 {
    const target = this.renderer.getRenderTarget();
    return target ? new THREE.Vector2(target.width, target.height) : this.renderer.getDrawingBufferSize(new THREE.Vector2());
  }

  /** The difference view's targets exist only while it is shown. */
  private updateDifferencePass(wanted: boolean): void {
    if (wanted) this.differencePass ??= new (this.late().DifferencePass)(this.renderer);
    else if (this.differencePass) {
      this.differencePass.dispose();
      this.differencePass = null;
    }
  }

  /** Both sides full-frame into their targets, then right minus left onto the canvas. */
  private drawDifference(pass: DifferencePass, { settings, variant, compareVariant, viewShows }: ViewRequest, size: THREE.Vector2): void {
    const background = new THREE.Color(...hexToVector(settings.background).toArray());
    const shown = [variant, compareVariant!, ...(viewShows ?? [])];
    for (const [side, sideVariant] of [
      ['left', compareVariant!],
      ['right', variant],
    ] as const) {
      this.prepareMesh(side, sideSettings(settings, side), sideVariant, { shown, width: size.x, height: size.y });
      pass.renderSide(side, this.scene, this.camera, size.x, size.y, background);
    }
    pass.composite(settings.differenceGain);
  }

  /**
   * Two sides, one camera and light. split: the full view drawn twice, each clipped to its
   * side of the divider. side-by-side: each side gets half the width and its own viewport.
   */
  private drawComparison({ settings, variant, compareVariant, viewShows }: ViewRequest): void {
    const renderer = this.renderer;
    const css = renderer.getSize(new THREE.Vector2());
    const target = renderer.getRenderTarget();
    // pixels per CSS pixel of what is drawn into: the canvas, or the still frame's target
    const ratio = target ? target.width / css.x : renderer.getPixelRatio();
    // three scales viewport and scissor by the pixel ratio on the canvas only; in a target they are its pixels
    const unit = target ? ratio : 1;
    const variants = { left: compareVariant!, right: variant };
    const shown = [variant, compareVariant!, ...(viewShows ?? [])];
    renderer.setScissorTest(true);
    try {
      for (const view of this.sideViews(settings)) {
        const camera = this.sideCamera(view);
        const [x, y, width, height] = view.viewport;
        renderer.setViewport(x * unit, y * unit, width * unit, height * unit);
        renderer.setScissor(view.x0 * unit, 0, (view.x1 - view.x0) * unit, css.y * unit);
        const devicePixels = view.viewport.map((v) => Math.round(v * ratio)) as [number, number, number, number];
        this.prepareMesh(view.side, sideSettings(settings, view.side), variants[view.side], {
          shown,
          width: Math.round(css.x * ratio),
          height: Math.round(css.y * ratio),
          viewport: devicePixels,
          camera,
        });
        renderer.render(this.scene, camera);
      }
    } finally {
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, css.x, css.y);
    }
  }
}
