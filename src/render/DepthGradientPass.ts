/**
 * Pass 1 of the paper's Hessian curvature and of the peer methods (radiance scaling, the
 * screen-space cavity): the mesh drawn with the PASS_DEPTH_GRADIENT variant into a float
 * target (half-float where float is not renderable), which pass 2 reads through the
 * `depthGradientMap` uniform. It exists only while such a variant is shown; dispose()
 * frees its target.
 */
import * as THREE from 'three';
import { renderInto } from './renderInto.ts';

export class DepthGradientPass {
  private target: THREE.WebGLRenderTarget | null = null;

  constructor(private readonly renderer: THREE.WebGLRenderer) {}

  /** Renders pass 1 at width x height and points the uniforms at its result. */
  render(
    scene: THREE.Scene,
    camera: THREE.PerspectiveCamera,
    width: number,
    height: number,
    uniforms: Record<string, THREE.IUniform>,
    viewport: [number, number, number, number] = [0, 0, width, height],
  ): void {
    const target = this.targetOfSize(width, height);
    const [x, y, w, h] = viewport;
    target.viewport.set(x, y, w, h);
    target.scissor.set(x, y, w, h);
    target.scissorTest = w !== width || h !== height;
    renderInto(this.renderer, scene, camera, target);
    uniforms.depthGradientMap.value = target.texture;
    uniforms.pixelFootprintPerDepth.value = (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2)) / (h * camera.zoom);
    uniforms.viewportCentre.value.set(x + w / 2, y + h / 2);
    uniforms.pixelRatio.value = this.renderer.getPixelRatio();
  }

  dispose(): void {
    this.target?.dispose();
    this.target = null;
  }

  private targetOfSize(width: number, height: number): THREE.WebGLRenderTarget {
    if (this.target && this.target.width === width && this.target.height === height) return this.target;
    this.dispose();
    const type = this.renderer.extensions.has('EXT_color_buffer_float') ? THREE.FloatType : THREE.HalfFloatType;
    this.target = new THREE.WebGLRenderTarget(width, height, {
      type,
      format: THREE.RGBAFormat,
      minFilter: THREE.NearestFilter,
      magFilter: THREE.NearestFilter,
      generateMipmaps: false,
      depthBuffer: true,
    });
    return this.target;
  }
}
