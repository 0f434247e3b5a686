/**
 * The moments of a set of offsets and the linear tilt (1 + mu . d) of their weights that
 * zeroes the first moment: the coarse grid's operator and its prolongation both use it, so
 * that uneven centroids do not make a drift (coarseGrid.ts).
 */

const scratchTilt = new Float64Array(3);

/**
 * Adds offset d (in cells) with its falloff weight b = (1 - |d|²)²₊ (or 1 when not `falloff`):
 * moments = [sum b, sum b d (3), sum b d d^T (xx, yy, zz, xy, xz, yz)].
 */
export function accumulateMoments(moments: Float64Array, dx: number, dy: number, dz: number, falloff: boolean): void {
  const f = 1 - (dx * dx + dy * dy + dz * dz);
  if (falloff && f <= 0) return;
  const b = falloff ? f * f : 1;
  moments[0] += b;
  moments[1] += b * dx;
  moments[2] += b * dy;
  moments[3] += b * dz;
  moments[4] += b * dx * dx;
  moments[5] += b * dy * dy;
  moments[6] += b * dz * dz;
  moments[7] += b * dx * dy;
  moments[8] += b * dx * dz;
  moments[9] += b * dy * dz;
}

/**
 * mu with (S + eps tr(S) I) mu = -m: the tilt that zeroes the first moment m. The
 * regularisation keeps mu small along the normal, where a curved ring's offsets hardly vary.
 */
export function tilt(moments: Float64Array): Float64Array {
  const eps = 0.05 * (moments[4] + moments[5] + moments[6]);
  const a = moments[4] + eps,
    d = moments[5] + eps,
    f = moments[6] + eps,
    b = moments[7],
    c = moments[8],
    e = moments[9];
  // symmetric [[a b c] [b d e] [c e f]], by its adjugate
  const A = d * f - e * e,
    B = c * e - b * f,
    C = b * e - c * d,
    D = a * f - c * c,
    E = b * c - a * e,
    F = a * d - b * b;
  const det = a * A + b * B + c * C;
  if (!(Math.abs(det) > 1e-30)) return scratchTilt.fill(0);
  const mx = -moments[1],
    my = -moments[2],
    mz = -moments[3];
  scratchTilt[0] = (A * mx + B * my + C * mz) / det;
  scratchTilt[1] = (B * mx + D * my + E * mz) / det;
  scratchTilt[2] = (C * mx + E * my + F * mz) / det;
  return scratchTilt;
}
