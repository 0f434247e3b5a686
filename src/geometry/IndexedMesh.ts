/**
 * The mesh representation shared by every geometry module: a flat, indexed triangle mesh
 * in typed arrays, so it can be built in a Worker and transferred without copying.
 */

export interface IndexedMesh {
  /** Vertex positions as xyz triples (length = 3 × vertex count). */
  positions: Float32Array;
  /** Triangle corners as vertex-index triples (length = 3 × triangle count). */
  indices: Uint32Array;
}
