/** A side's smoothing widths (sigma and the detail floor), as the Worker is asked for them. */
import type { SmoothingSetting } from '../geometry/prepareMesh.ts';

export type { SmoothingSetting } from '../geometry/prepareMesh.ts';

/**
 * The mask is the band n_d - n_s between the floor and sigma: a floor at or above sigma
 * leaves no band (no enhancement), not an inverted one, so it is taken as sigma there.
 */
export function smoothingOf(settings: SmoothingSetting): SmoothingSetting {
  return { sigma: settings.sigma, detailSigma: Math.min(settings.detailSigma, settings.sigma) };
}

/** Whether two sides' widths smooth alike (as smoothingOf takes them). */
export function sameSmoothing(a: SmoothingSetting, b: SmoothingSetting): boolean {
  const [x, y] = [smoothingOf(a), smoothingOf(b)];
  return x.sigma === y.sigma && x.detailSigma === y.detailSigma;
}
