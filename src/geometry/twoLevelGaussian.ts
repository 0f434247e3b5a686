/**
 * The two-level surface Gaussian: a wide sigma on a big mesh is smoothed on a coarse grid of
 * vertex clusters (coarseGrid.ts), not on the vertices: restrict, run the heat kernel on the
 * clusters (coarseHeatKernel.ts) by what the two transfers' blurs leave of sigma, prolong
 * (coarseTransfer.ts). A chunk of its own: surfaceGaussian.ts takes this path once
 * loadTwoLevelPath has loaded it, which the Worker does for a big mesh only (the default
 * scene's mesh is small, and its initial JS does not carry this).
 */
import type { SurfaceGaussianOperator } from './surfaceOperator.ts';
import { buildCoarseGrid } from './coarseGrid.ts';
import { coarseHeatKernel, coarseOperator } from './coarseHeatKernel.ts';
import { prolongFromGrid, restrictToGrid } from './coarseTransfer.ts';
import { releaseBuffers } from './releaseBuffers.ts';

/** Frees the operator's coarse grid and its operator. */
export function releaseCoarse(operator: SurfaceGaussianOperator): void {
  if (!operator.coarse) return;
  const { grid, operator: coarse } = operator.coarse;
  releaseBuffers(grid.cluster, grid.memberCount, grid.positions, grid.ringStart, grid.ring, grid.wideStart, grid.wide);
  releaseBuffers(coarse.scale, coarse.edgeWeight);
  operator.coarse = undefined;
}

/** The coarse grid and operator of this cell size, built or kept on the operator (for the next sigma of its octave). */
function coarseLevel(operator: SurfaceGaussianOperator, cellSize: number): NonNullable<SurfaceGaussianOperator['coarse']> {
  if (operator.coarse?.grid.cellSize !== cellSize) {
    releaseCoarse(operator);
    const grid = buildCoarseGrid(operator.positions!, operator.adjacency.indices, operator.adjacency.degree.length, cellSize);
    operator.coarse = { grid, operator: coarseOperator(grid) };
  }
  return operator.coarse;
}

/** exp(-(sigma² / 2) M) of `values` through the coarse grid of `cellSize` (as applySurfaceGaussian). */
export function applyTwoLevelGaussian(
  values: Float32Array,
  operator: SurfaceGaussianOperator,
  sigma: number,
  cellSize: number,
  onProgress?: (fraction: number) => void,
  consumeInput = false,
): Float32Array {
  const { grid, operator: coarse } = coarseLevel(operator, cellSize);
  // sigma spans >= 2.5 cells, the blurs about half a cell: the coarse sigma stays above 2 cells
  const coarseSigma = Math.sqrt(Math.max(0, sigma * sigma - grid.addedVariance));
  const restricted = restrictToGrid(grid, values);
  const smoothed = coarseHeatKernel(grid, coarse, restricted, coarseSigma, (f) => onProgress?.(0.95 * f));
  const result = consumeInput ? values : new Float32Array(values.length);
  prolongFromGrid(grid, operator.positions!, smoothed, result);
  releaseBuffers(smoothed);
  onProgress?.(1);
  return result;
}
