/**
 * Chebyshev coefficients of the heat kernel exp(-t λ) on a spectrum λ in [0, Λ].
 *
 * With λ = Λ (1 + x) / 2 and β = t Λ / 2, exp(-t λ) = e^{-β} e^{-β x}, and the expansion of
 * e^{-β x} in Chebyshev polynomials has modified Bessel functions as coefficients:
 *   exp(-t λ) = c_0 / 2 + Σ_{k ≥ 1} c_k T_k(x),   c_k = 2 (-1)^k e^{-β} I_k(β).
 * e^{-β} I_k(β) ≈ exp(-k² / 2β) / sqrt(2π β), so the degree that reaches a tolerance grows
 * like sqrt(β): with the spectrum bound of a mesh Laplacian, like sigma / edge length.
 */

/** Largest |error| of the truncated series on [0, Λ] that degreeFor aims at. */
export const HEAT_KERNEL_TOLERANCE = 1e-3;

/**
 * The coefficients c_0 .. c_d, d the smallest degree whose dropped terms add up to at most
 * `tolerance` (the series' largest error on the interval: |T_k| <= 1).
 */
export function heatKernelCoefficients(beta: number, tolerance = HEAT_KERNEL_TOLERANCE): Float64Array {
  if (!(beta >= 0) || !Number.isFinite(beta)) throw new RangeError(`heatKernelCoefficients: beta must be finite and >= 0, got ${beta}`);
  if (beta === 0) return Float64Array.of(2); // exp(0) = 1 = c_0 / 2
  const scaled = scaledBesselI(beta, Math.ceil(12 * Math.sqrt(beta) + 30));
  // the tail sums from the top, so the degree is where the remainder first exceeds the tolerance
  let degree = scaled.length - 1;
  let tail = 0;
  while (degree > 0 && tail + 2 * scaled[degree] <= tolerance) tail += 2 * scaled[degree--];
  const coefficients = new Float64Array(degree + 1);
  for (let k = 0; k <= degree; k++) coefficients[k] = 2 * (k % 2 === 0 ? 1 : -1) * scaled[k];
  return coefficients;
}

/**
 * e^{-β} I_k(β) for k = 0 .. count - 1, by Miller's backward recurrence
 * I_{k-1} = I_{k+1} + (2k / β) I_k, normalised with e^β = I_0 + 2 Σ_{k ≥ 1} I_k.
 * `count` must reach well past where the values fall below double precision (12 sqrt(β) + 30 does).
 */
export function scaledBesselI(beta: number, count: number): Float64Array {
  const values = new Float64Array(count);
  let above = 0; // I_{k+1}
  let current = 1e-300; // I_k, arbitrary start far above the terms that matter
  let sum = 0;
  for (let k = count + 20; k >= 1; k--) {
    const below = above + ((2 * k) / beta) * current;
    above = current;
    current = below; // now I_{k-1}
    if (k - 1 < count) values[k - 1] = current;
    sum += k - 1 === 0 ? current : 2 * current;
    if (current > 1e250) {
      // rescale everything so far; the ratio is all that matters
      for (let j = k - 1; j < count; j++) values[j] *= 1e-250;
      above *= 1e-250;
      current *= 1e-250;
      sum *= 1e-250;
    }
  }
  for (let k = 0; k < count; k++) values[k] /= sum;
  return values;
}
