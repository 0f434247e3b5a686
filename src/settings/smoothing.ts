/** A side's smoothing widths (sigma and the detail floor), as the Worker is asked for them. */
import type { SmoothingSetting } from '../geometry/prepareMesh.ts';

export type { SmoothingSetting } from '../geometry/prepareMesh.ts';

export function smoothingOf(settings: SmoothingSetting): SmoothingSetting {
  return { sigma: settings.sigma, detailSigma: settings.detailSigma };
}

export function sameSmoothing(a: SmoothingSetting, b: SmoothingSetting): boolean {
  return a.sigma === b.sigma && a.detailSigma === b.detailSigma;
}
