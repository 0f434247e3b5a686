/**
 * Curvature under chosen surface points, read as floats from the app: the curvature
 * read-back, with the object-space position read-back telling which point each pixel shows.
 */
import type { Page } from '@playwright/test';

export type SurfaceRegion =
  /** sphere pixels whose normal is within acos(0.9) of the view axis (+z): away from the silhouette */
  | { kind: 'sphere-front' }
  /** torus (axis z) pixels with cos(v) above or below a bound: v = 0 is the outer equator */
  | { kind: 'torus-ring'; majorRadius: number; minorRadius: number; cosAbove?: number; cosBelow?: number }
  /** a height-field patch's centre: |x| and |y| below halfWidth (truth there from the saddle's closed form) */
  | { kind: 'box'; halfWidth: number };

export interface CurvatureStats {
  count: number;
  median: number;
  p05: number;
  p95: number;
  /** median of |estimate - truth| / |truth|, truth from the closed form */
  medianRelativeError: number;
}

export async function curvatureStats(page: Page, region: SurfaceRegion): Promise<CurvatureStats> {
  return page.evaluate(async (region) => {
    const curvature = await window.shading.measure('curvature');
    const position = await window.shading.measure('position');
    const radius = window.shading.modelInfo()!.radius; // the curvature's unit length
    const values: number[] = [];
    const relativeErrors: number[] = [];
    for (let i = 0; i < curvature.data.length; i += 4) {
      if (position.data[i + 3] !== 1) continue; // background
      const [x, y, z] = [position.data[i], position.data[i + 1], position.data[i + 2]];
      let inside: boolean;
      let truth: number;
      if (region.kind === 'sphere-front') {
        const r = Math.hypot(x, y, z);
        inside = z / r > 0.9;
        truth = radius / r;
      } else if (region.kind === 'box') {
        inside = Math.abs(x) < region.halfWidth && Math.abs(y) < region.halfWidth;
        const w2 = 1 + x * x + y * y;
        truth = (radius * (x * x - y * y)) / (2 * w2 * Math.sqrt(w2)); // saddle z = (x² - y²)/2
      } else {
        const R = region.majorRadius;
        const r = region.minorRadius;
        const cosV = (Math.hypot(x, y) - R) / r;
        inside = (region.cosAbove === undefined || cosV > region.cosAbove) && (region.cosBelow === undefined || cosV < region.cosBelow);
        truth = (radius * (R + 2 * r * cosV)) / (2 * r * (R + r * cosV));
      }
      if (!inside) continue;
      values.push(curvature.data[i]);
      relativeErrors.push(Math.abs(curvature.data[i] - truth) / Math.abs(truth));
    }
    const quantile = (list: number[], q: number) => list[Math.min(list.length - 1, Math.floor(q * list.length))];
    values.sort((a, b) => a - b);
    relativeErrors.sort((a, b) => a - b);
    return {
      count: values.length,
      median: quantile(values, 0.5),
      p05: quantile(values, 0.05),
      p95: quantile(values, 0.95),
      medianRelativeError: quantile(relativeErrors, 0.5),
    };
  }, region);
}

/** The curvature read-back after `patch`: one value per pixel in a fixed order, NaN where the background shows. */
export async function curvatureValues(page: Page, patch: Record<string, unknown>): Promise<number[]> {
  return page.evaluate(async (p) => {
    await window.shading.set(p);
    const { data } = await window.shading.measure('curvature');
    const values: number[] = [];
    for (let i = 0; i < data.length; i += 4) values.push(data[i + 1] > 0.5 ? data[i] : NaN);
    return values;
  }, patch);
}
