/**
 * The curvature views' diverging colour map (after Moreland's "cool to warm"): concave
 * blue, flat grey, convex red. One table for the shader uniform and the on-screen legend.
 */
export type Rgb = readonly [number, number, number];

export const DIVERGING_COLORMAP: readonly Rgb[] = [
  [0.23, 0.299, 0.754],
  [0.353, 0.472, 0.893],
  [0.484, 0.626, 0.975],
  [0.667, 0.779, 0.993],
  [0.865, 0.865, 0.865],
  [0.958, 0.764, 0.67],
  [0.968, 0.619, 0.483],
  [0.897, 0.439, 0.334],
  [0.706, 0.016, 0.15],
];

/** The colour of a value in [-1, 1], interpolated as the shader does. */
export function divergingColor(signedValue: number): Rgb {
  const last = DIVERGING_COLORMAP.length - 1;
  const t = Math.min(1, Math.max(0, 0.5 + 0.5 * signedValue)) * last;
  const i = Math.min(Math.floor(t), last - 1);
  const f = t - i;
  const a = DIVERGING_COLORMAP[i];
  const b = DIVERGING_COLORMAP[i + 1];
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}
