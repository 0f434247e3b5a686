/**
 * What a coarse grid holds (coarseGrid.ts builds it; the transfers and the coarse operator
 * read it). Its own file: the builder measures the transfers' blur (coarseTransfer.ts), and
 * the transfers would otherwise import the builder for this type.
 */

export interface CoarseGrid {
  cellSize: number;
  /** Each fine vertex's cluster. */
  cluster: Uint32Array;
  memberCount: Uint32Array;
  /** Cluster centroids, xyz. */
  positions: Float32Array;
  /** Each cluster's coarse neighbours (CSR), for the prolongation. */
  ringStart: Uint32Array;
  ring: Uint32Array;
  /** The clusters within WIDE_RING (coarseGrid.ts) cells of each, two coarse edges away at most (CSR), for the coarse operator. */
  wideStart: Uint32Array;
  wide: Uint32Array;
  /** The per-axis variance the restriction and the prolongation add, in length². */
  addedVariance: number;
}
