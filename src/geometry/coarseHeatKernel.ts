/**
 * The heat kernel on the coarse grid (coarseGrid.ts): its operator, from distance falloffs
 * over the wide rings tilted to a zero first moment, and the Chebyshev series on it.
 */

import type { CoarseGrid } from './coarseGridLayout.ts';
import { WIDE_RING } from './coarseGrid.ts';
import { accumulateMoments, tilt } from './tiltedWeights.ts';
import { heatKernelCoefficients } from './chebyshevHeatKernel.ts';
import { releaseBuffers } from './releaseBuffers.ts';

const scratchMoments = new Float64Array(10);
const NO_TILT = new Float64Array(3);

/**
 * The coarse heat operator: M = H (I - W), W's row i the uniform weights over i's coarse
 * ring tilted (as the prolongation's) to a zero first moment: the plain random walk drifts
 * where centroids lie unevenly, and the coarse grid's do. h_i = 4 / sum_j w_ij |d_ij|².
 * Y = (2 / Λ) M - I as edge weights: Y x_i = (a_i - 1) x_i - sum_j edgeWeight_ij x_j.
 */
export interface CoarseOperator {
  scale: Float32Array;
  edgeWeight: Float32Array;
  spectralBound: number;
}

export function coarseOperator(grid: CoarseGrid): CoarseOperator {
  const { wideStart: ringStart, wide: ring, positions, cellSize } = grid;
  const count = ringStart.length - 1;
  const scale = new Float32Array(count);
  const edgeWeight = new Float32Array(ring.length);
  const moments = scratchMoments;
  const unit = WIDE_RING * cellSize; // offsets in units of the ring's reach: the falloff is (1 - |d|²)²
  const offset = (i: number, j: number, a: number) => (positions[3 * j + a] - positions[3 * i + a]) / unit;
  let scaleSum = 0,
    scaled = 0;
  for (let i = 0; i < count; i++) {
    moments.fill(0);
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++)
      accumulateMoments(moments, offset(i, ring[r], 0), offset(i, ring[r], 1), offset(i, ring[r], 2), true);
    const [mx, my, mz] = moments[0] > 0 ? tilt(moments) : NO_TILT;
    let weightSum = 0,
      second = 0;
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++) {
      const dx = offset(i, ring[r], 0),
        dy = offset(i, ring[r], 1),
        dz = offset(i, ring[r], 2);
      const d2 = dx * dx + dy * dy + dz * dz;
      const w = Math.max(0, 1 - d2) ** 2 * Math.max(0, 1 + mx * dx + my * dy + mz * dz);
      edgeWeight[r] = w;
      weightSum += w;
      second += w * d2;
    }
    // a cluster with no other within reach (a long edge's end) keeps its value: weights 0
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++) edgeWeight[r] = weightSum > 0 ? edgeWeight[r] / weightSum : 0;
    // in 1 / cellSize², the series' unit
    scale[i] = weightSum > 0 && second > 0 ? (4 * weightSum) / (second * WIDE_RING * WIDE_RING) : 0;
    if (scale[i] > 0) {
      scaleSum += scale[i];
      scaled++;
    }
  }
  const cap = scaled > 0 ? (4 * scaleSum) / scaled : 0;
  let largest = 0;
  for (let i = 0; i < count; i++) largest = Math.max(largest, (scale[i] = Math.min(scale[i], cap)));
  const spectralBound = 2 * largest;
  for (let i = 0; i < count; i++) {
    scale[i] = spectralBound > 0 ? (2 * scale[i]) / spectralBound : 0;
    for (let r = ringStart[i]; r < ringStart[i + 1]; r++) edgeWeight[r] *= scale[i];
  }
  return { scale, edgeWeight, spectralBound };
}

/** exp(-(sigma² / 2) M) on the coarse grid (Chebyshev series, as surfaceGaussian.ts on the mesh); consumes `values`. */
export function coarseHeatKernel(
  grid: CoarseGrid,
  operator: CoarseOperator,
  values: Float32Array,
  sigma: number,
  onProgress?: (fraction: number) => void,
): Float32Array {
  const relative = sigma / grid.cellSize;
  const coefficients = heatKernelCoefficients(((relative * relative) / 2) * (operator.spectralBound / 2));
  const degree = coefficients.length - 1;
  let previous: Float32Array = values;
  let current: Float32Array = new Float32Array(values.length);
  const sum = new Float32Array(values.length);
  const step = (source: Float32Array, target: Float32Array, factor: number, keep: number, sumWeight: number) => {
    const { scale, edgeWeight } = operator;
    const { wideStart: ringStart, wide: ring } = grid;
    for (let i = 0, o = 0; i < scale.length; i++, o += 3) {
      const diagonal = factor * (scale[i] - 1);
      let x = diagonal * source[o],
        y = diagonal * source[o + 1],
        z = diagonal * source[o + 2];
      for (let r = ringStart[i]; r < ringStart[i + 1]; r++) {
        const w = factor * edgeWeight[r],
          j3 = 3 * ring[r];
        x -= w * source[j3];
        y -= w * source[j3 + 1];
        z -= w * source[j3 + 2];
      }
      target[o] = x + keep * target[o];
      target[o + 1] = y + keep * target[o + 1];
      target[o + 2] = z + keep * target[o + 2];
      sum[o] += sumWeight * source[o];
      sum[o + 1] += sumWeight * source[o + 1];
      sum[o + 2] += sumWeight * source[o + 2];
    }
  };
  if (degree === 0) {
    for (let i = 0; i < sum.length; i++) sum[i] = (coefficients[0] / 2) * values[i];
  } else {
    step(previous, current, 1, 0, coefficients[0] / 2);
    onProgress?.(1 / degree);
    for (let k = 1; k < degree; k++) {
      step(current, previous, 2, -1, coefficients[k]);
      [previous, current] = [current, previous];
      onProgress?.((k + 1) / degree);
    }
    for (let i = 0; i < sum.length; i++) sum[i] += coefficients[degree] * current[i];
  }
  releaseBuffers(previous, current);
  return sum;
}
