/**
 * The view as drawn now at `scale` x the canvas's CSS size, rendered at that size (not
 * upscaled) and copied into a 2D canvas. The drawing buffer is enlarged, drawn once,
 * copied, restored and redrawn in one task, so the page never shows the large frame.
 * Sizes beyond the GPU's limits or the pixel budget are reduced (fitCaptureSize, which says why).
 */
import * as THREE from 'three';
import { fitCaptureSize, type CapturedImage } from './captureSize.ts';

/**
 * `draw` draws what is captured into the canvas at the renderer's current size; `redraw`
 * draws the view back at the canvas's own size afterwards (by default `draw` again).
 */
export function captureDrawing(renderer: THREE.WebGLRenderer, scale: number, draw: () => void, redraw = draw): CapturedImage {
  const gl = renderer.getContext();
  const css = renderer.getSize(new THREE.Vector2());
  const ratio = renderer.getPixelRatio();
  const viewportDims = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
  const fitted = fitCaptureSize({ width: css.x, height: css.y }, scale, {
    maxRenderbufferSize: gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number,
    maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE) as number,
    maxViewportDims: [viewportDims[0], viewportDims[1]],
  });
  const copy = document.createElement('canvas');
  try {
    // pixel ratio 1 over a "CSS" size of the target: the app's draw works in those units
    renderer.setDrawingBufferSize(fitted.width, fitted.height, 1);
    // the browser may give a smaller drawing buffer than asked (its own canvas limit)
    if (gl.drawingBufferWidth !== fitted.width || gl.drawingBufferHeight !== fitted.height) {
      Object.assign(fitted, {
        width: gl.drawingBufferWidth,
        height: gl.drawingBufferHeight,
        limitedBy: "the browser's largest WebGL canvas",
      });
      renderer.setDrawingBufferSize(fitted.width, fitted.height, 1);
    }
    copy.width = fitted.width;
    copy.height = fitted.height;
    draw();
    const context = copy.getContext('2d');
    if (!context) throw new Error('this browser could not create a 2D canvas for the export');
    context.drawImage(renderer.domElement, 0, 0);
  } finally {
    renderer.setDrawingBufferSize(css.x, css.y, ratio);
    redraw();
  }
  return { ...fitted, base: { width: css.x, height: css.y }, canvas: copy };
}
