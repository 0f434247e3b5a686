/**
 * The surface Gaussian's operator of a mesh, as data: surfaceGaussian.ts builds and applies
 * it, the two-level path (twoLevelGaussian.ts) reads it and keeps its coarse level on it.
 * Its own file so that the lazily loaded path needs no import of surfaceGaussian.ts.
 */

import type { VertexAdjacency } from './vertexAdjacency.ts';
import type { CoarseGrid } from './coarseGridLayout.ts';
import type { CoarseOperator } from './coarseHeatKernel.ts';

export interface SurfaceGaussianOperator {
  adjacency: VertexAdjacency;
  /** b_i = 2 h_i / (Λ deg_i): Y v_i = (b_i deg_i - 1) v_i - b_i Σ_{j ~ i} v_j. 0 for a vertex without neighbours. */
  neighbourWeight: Float32Array;
  /** Λ, the bound of M's spectrum, in 1 / lengthUnit². */
  spectralBound: number;
  /** The root mean square ring edge: h is kept in its units, so models 1e-20 or 1e30 across stay in float range. */
  lengthUnit: number;
  /** The RMS edge over the triangles' corners (the two-level path's cells are measured in it: the same with or without the adjacency's corrections). */
  cellUnit?: number;
  /** The mesh's positions (not a copy), for the two-level path; without them (or detached) the series runs on the mesh. */
  positions?: Float32Array;
  /** The series' cost (products x vertices) and the mesh size from which the two-level path is taken, if not COARSE_FROM_WORK and COARSE_FROM_VERTICES of surfaceGaussian.ts (tests take it on smaller meshes). */
  twoLevelFrom?: { work: number; vertices: number };
  /** The last coarse grid and its operator, kept for the next sigma of the same octave. */
  coarse?: { grid: CoarseGrid; operator: CoarseOperator };
}
