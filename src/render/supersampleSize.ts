/**
 * How large the still frame's supersampled target is: exactly twice the drawing buffer in
 * each direction (2 x 2 samples per canvas pixel, so a box filter maps it back), or null
 * when that does not fit the GPU or the budget, and the still frame stays the 1x frame.
 * On a pixel-ratio-2 screen the drawing buffer is already twice the CSS size, so the
 * target would be four times it: the budget is what keeps that in bounds.
 */
import type { GpuLimits, Size } from '../export/captureSize.ts';

/** Samples per canvas pixel in each direction. */
export const SUPERSAMPLING = 2;

/**
 * At most one 4K UHD frame (3840 x 2160 = 8.3 MP): 66 MB of colour and depth, kept while
 * the view rests. A 1920 x 1080 canvas at pixel ratio 1 fits; a pixel-ratio-2 laptop
 * screen, whose pixels are small enough already, stays 1x.
 */
export const MAX_SUPERSAMPLE_PIXELS = 3840 * 2160;

export function supersampleSize(drawingBuffer: Size, gpu: GpuLimits, maxPixels = MAX_SUPERSAMPLE_PIXELS): Size | null {
  const width = drawingBuffer.width * SUPERSAMPLING;
  const height = drawingBuffer.height * SUPERSAMPLING;
  if (!(width > 0 && height > 0)) return null;
  // the depth buffer is a renderbuffer, the colour a texture, and one viewport covers it all
  const widthLimit = Math.min(gpu.maxRenderbufferSize, gpu.maxTextureSize, gpu.maxViewportDims[0]);
  const heightLimit = Math.min(gpu.maxRenderbufferSize, gpu.maxTextureSize, gpu.maxViewportDims[1]);
  if (width > widthLimit || height > heightLimit || width * height > maxPixels) return null;
  return { width, height };
}
