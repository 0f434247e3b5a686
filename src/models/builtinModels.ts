/**
 * The models that ship with the app, as raw triangle data. Plain TypeScript (no three.js)
 * so that the geometry Worker can build them off the main thread.
 */
import * as bunny from 'bunny';
import type { ModelId } from '../settings/Settings.ts';
import type { IndexedMesh } from '../geometry/IndexedMesh.ts';
import { createBumpyShape } from '../geometry/bumpyShape.ts';
import { createSphere, createTorus } from '../geometry/analyticSurfaces.ts';

/** Proportions chosen so the inner ring is concave: mean curvature < 0 needs r > R/2. */
export const TORUS_MAJOR_RADIUS = 1;
export const TORUS_MINOR_RADIUS = 0.6;

export function builtinModel(id: ModelId): IndexedMesh {
  switch (id) {
    case 'bumpy':
      return createBumpyShape();
    case 'bunny':
      return bunnyMesh();
    case 'sphere':
      return createSphere(1, 6);
    case 'torus':
      return createTorus(TORUS_MAJOR_RADIUS, TORUS_MINOR_RADIUS, 256, 128);
  }
}

function bunnyMesh(): IndexedMesh {
  const { positions, cells } = bunny;
  return {
    positions: Float32Array.from(positions.flat()),
    indices: Uint32Array.from(cells.flat()),
  };
}
