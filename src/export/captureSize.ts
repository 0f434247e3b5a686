/**
 * How large an exported image may be: scale x the canvas's CSS size, reduced (keeping the
 * aspect) to what the GPU can render in one pass and to a pixel budget.
 */

/** The scales the panel and the API offer. */
export const EXPORT_SCALES = [1, 2, 4] as const;
export type ExportScale = (typeof EXPORT_SCALES)[number];

/**
 * At most one 8K UHD frame (7680 x 4320 = 33.2 MP) per exported image: 133 MB of RGBA,
 * several times that on the GPU with multisampling and depth, and seconds of PNG encoding.
 */
export const MAX_EXPORT_PIXELS = 7680 * 4320;

export interface Size {
  width: number;
  height: number;
}

export interface GpuLimits {
  maxRenderbufferSize: number;
  maxTextureSize: number;
  maxViewportDims: [number, number];
}

export interface FittedSize extends Size {
  requested: Size;
  /** Why the size was reduced, in words for the user; null when it was not. */
  limitedBy: string | null;
}

export function isExportScale(value: unknown): value is ExportScale {
  return (EXPORT_SCALES as readonly unknown[]).includes(value);
}

/** scale x base, shrunk uniformly until it fits every limit. */
export function fitCaptureSize(base: Size, scale: number, gpu: GpuLimits, maxPixels = MAX_EXPORT_PIXELS): FittedSize {
  if (!(scale > 0) || !Number.isFinite(scale)) throw new Error(`export scale must be a positive number, got ${scale}`);
  const requested = { width: Math.max(1, Math.round(base.width * scale)), height: Math.max(1, Math.round(base.height * scale)) };
  // the colour buffer is a renderbuffer, the hessian estimator's pass a texture, and one viewport covers it all
  const widthLimit = Math.min(gpu.maxRenderbufferSize, gpu.maxTextureSize, gpu.maxViewportDims[0]);
  const heightLimit = Math.min(gpu.maxRenderbufferSize, gpu.maxTextureSize, gpu.maxViewportDims[1]);
  const limits: [number, string][] = [
    [widthLimit / requested.width, `the GPU's largest image width (${widthLimit} px)`],
    [heightLimit / requested.height, `the GPU's largest image height (${heightLimit} px)`],
    [Math.sqrt(maxPixels / (requested.width * requested.height)), `the export budget of ${(maxPixels / 1e6).toFixed(1)} megapixels`],
  ];
  const [factor, reason] = limits.reduce((a, b) => (b[0] < a[0] ? b : a));
  if (factor >= 1) return { ...requested, requested, limitedBy: null };
  return {
    width: Math.max(1, Math.floor(requested.width * factor)),
    height: Math.max(1, Math.floor(requested.height * factor)),
    requested,
    limitedBy: reason,
  };
}

/** "asked 6400 x 4800, gave 5400 x 4050: <reason>" */
export function reductionNotice(what: string, size: FittedSize): string | null {
  if (!size.limitedBy) return null;
  return `${what} reduced to ${size.width} × ${size.height} px (asked ${size.requested.width} × ${size.requested.height}) by ${size.limitedBy}.`;
}

/** A captured view: the pixels in a 2D canvas of the given size. */
export interface CapturedImage extends FittedSize {
  /** The canvas's CSS size the scale applies to. */
  base: Size;
  canvas: HTMLCanvasElement;
}
