/**
 * Which crease angle a mesh is split at (see splitCreases.ts), from the user's choice:
 * - 'off': none;
 * - 'on': the crease angle as set;
 * - 'auto': the crease angle, only where the mesh looks like a machined part. A CAD part's
 *   dihedral angles are bimodal: nearly all edges are almost flat and its creases stand
 *   apart (fandisk: 700 edges above 60 degrees, 22 between 30 and 60). On a scan the sharp
 *   edges are the tail of one continuous distribution of noise and fine detail (armadillo:
 *   242 above 60, 3697 between 30 and 60), and splitting them would cut the surface into
 *   facets. So 'auto' splits when the edges above the angle outnumber those between half
 *   the angle and the angle AUTO_MARGIN times over. The numbers come from
 *   `npm run measure:creases` (docs/creases.md).
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { countEdgesAbove } from './dihedralAngles.ts';
import { CREASES_OFF } from './splitCreases.ts';

export const CREASE_MODES = ['auto', 'on', 'off'] as const;
export type CreaseMode = (typeof CREASE_MODES)[number];

export interface CreaseSetting {
  mode: CreaseMode;
  /** Dihedral angle in degrees above which an edge is hard. */
  angleDegrees: number;
}

/** Edges above the angle must outnumber those in (angle / 2, angle] by this factor (measured: scans <= 0.5, fandisk 32 at 60 degrees). */
export const AUTO_MARGIN = 4;

export interface CreaseDecision {
  /** The angle to split at, CREASES_OFF for none. */
  angleDegrees: number;
  /** Edges above the angle, and in (angle / 2, angle], when 'auto' surveyed them (else NaN). */
  sharperEdges: number;
  bandEdges: number;
}

export function chooseCreaseAngle(mesh: IndexedMesh, setting: CreaseSetting): CreaseDecision {
  const { mode, angleDegrees } = setting;
  if (mode === 'off' || angleDegrees <= 0 || angleDegrees >= 180) return { angleDegrees: CREASES_OFF, sharperEdges: NaN, bandEdges: NaN };
  if (mode === 'on') return { angleDegrees, sharperEdges: NaN, bandEdges: NaN };
  const { sharper: sharperEdges, band: bandEdges } = countEdgesAbove(mesh, angleDegrees, angleDegrees / 2);
  const creased = sharperEdges > 0 && sharperEdges >= AUTO_MARGIN * bandEdges;
  return { angleDegrees: creased ? angleDegrees : CREASES_OFF, sharperEdges, bandEdges };
}
