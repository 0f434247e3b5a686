/**
 * Renders the scene into an RGBA32F target and reads it back: the 8-bit canvas rounds
 * values and hides NaN, so measurements (tests, reports) read floats instead.
 */
import * as THREE from 'three';
import { renderInto } from './renderInto.ts';

export interface FloatImage {
  width: number;
  height: number;
  /** RGBA, row 0 at the bottom (GL order). */
  data: Float32Array;
}

export function renderToFloatImage(
  renderer: THREE.WebGLRenderer,
  scene: THREE.Scene,
  camera: THREE.Camera,
  width: number,
  height: number,
): FloatImage {
  if (!renderer.extensions.has('EXT_color_buffer_float')) {
    throw new Error('float read-back needs EXT_color_buffer_float, which this browser lacks');
  }
  const target = new THREE.WebGLRenderTarget(width, height, { type: THREE.FloatType, format: THREE.RGBAFormat, depthBuffer: true });
  try {
    renderInto(renderer, scene, camera, target);
    const data = new Float32Array(width * height * 4);
    renderer.readRenderTargetPixels(target, 0, 0, width, height, data);
    return { width, height, data };
  } finally {
    target.dispose();
  }
}

/**
 * Renders once per output into one RGBA32F target, shading only the pixel (x, y) (GL
 * order) inside `viewport`, and reads that pixel back after each draw.
 */
export function renderFloatPixel(
  renderer: THREE.WebGLRenderer,
  scene: THREE.Scene,
  camera: THREE.Camera,
  size: { width: number; height: number; viewport: [number, number, number, number] },
  pixel: { x: number; y: number },
  outputs: number,
  selectOutput: (index: number) => void,
): Float32Array[] {
  if (!renderer.extensions.has('EXT_color_buffer_float')) {
    throw new Error('float read-back needs EXT_color_buffer_float, which this browser lacks');
  }
  const target = new THREE.WebGLRenderTarget(size.width, size.height, {
    type: THREE.FloatType,
    format: THREE.RGBAFormat,
    depthBuffer: true,
  });
  target.viewport.set(...size.viewport);
  target.scissor.set(pixel.x, pixel.y, 1, 1);
  target.scissorTest = true;
  try {
    const values: Float32Array[] = [];
    for (let index = 0; index < outputs; index++) {
      selectOutput(index);
      renderInto(renderer, scene, camera, target);
      const value = new Float32Array(4);
      renderer.readRenderTargetPixels(target, pixel.x, pixel.y, 1, 1, value);
      values.push(value);
    }
    return values;
  } finally {
    target.dispose();
  }
}
