/** Messages between the app and the geometry Worker. Buffers travel as transferables. */
import type { ModelId } from '../settings/Settings.ts';
import type { CreaseSetting } from '../geometry/creaseChoice.ts';
import type { SmoothingSetting } from '../geometry/prepareMesh.ts';

/**
 * Job ids under which a prepare goes on to answer K(n) and K(n_s) of the mesh it prepared
 * ('vertexCurvature' replies), without waiting to be asked: the vertex estimator's first
 * frame needs both, and the app may be busy drawing when the smoothed normals arrive.
 */
export interface CurvatureJobs {
  shading?: number;
  smoothed?: number;
}

/** What every prepare request carries besides its source. */
interface PrepareOptions {
  jobId: number;
  /** sigma and the detail floor, in per cent of the model radius. */
  smoothing: SmoothingSetting;
  creases: CreaseSetting;
  curvatureJobs?: CurvatureJobs;
  /**
   * From this many triangles on, a mesh is big (issue 14): the Worker keeps no smoothing
   * inputs for it, and a prepare with curvature jobs sends no plain frame: the mesh goes to
   * the app once its curvatures are done, so that the two sides never both hold its arrays.
   */
  bigMeshTriangles?: number;
}

export type GeometryRequest =
  | (PrepareOptions & { type: 'prepare'; source: { kind: 'builtin'; id: ModelId; tessellation: number } })
  | (PrepareOptions & { type: 'prepare'; source: { kind: 'triangles'; positions: Float32Array; indices: Uint32Array | null } })
  /** The mesh the Worker holds, prepared again (new crease setting): welding joins its split copies back first. */
  | (PrepareOptions & { type: 'prepare'; source: { kind: 'shown' } })
  | { type: 'smooth'; jobId: number; smoothing: SmoothingSetting }
  /** Exaggerated shading's normals at each sigma (per cent of the model radius), concatenated (multiScaleNormals.ts). */
  | { type: 'scaleNormals'; jobId: number; sigmas: number[] }
  | { type: 'vertexCurvature'; jobId: number }
  /**
   * What the vertex estimator's n' reads of a side, per vertex interleaved: K(n_b), and K of
   * `normals` (n_s, or the sharpened vertex normals) as if n_b were n; n_b is n_d of the detail
   * floor detailSigma (per cent of the model radius), n without one (geometryWorker.ts).
   */
  | { type: 'sharpeningCurvatures'; jobId: number; normals: Float32Array; detailSigma: number }
  /** A fresh Worker (after a cancel) takes over the mesh the app shows (prepared by job `meshJob`), for later re-smoothing. No reply. */
  | { type: 'adopt'; jobId: number; meshJob: number; geometry: PreparedGeometry };

/** The app's answer to 'needMesh': copies of the arrays it got from prepare job `meshJob`, or null when it no longer has them. */
export interface MeshReply {
  type: 'mesh';
  meshJob: number;
  mesh: MeshArrays | null;
}

/**
 * The shown mesh's arrays. A prepare gives them to the app (transferred, not copied) and
 * keeps only what re-smoothing reads; a later job that needs them asks the app for copies
 * ('needMesh'), which the Worker then keeps.
 */
export interface MeshArrays {
  positions: Float32Array;
  indices: Uint32Array;
  shadingNormals: Float32Array;
}

export interface PreparedGeometry {
  positions: Float32Array;
  indices: Uint32Array;
  shadingNormals: Float32Array;
  smoothedNormals: Float32Array;
  center: [number, number, number];
  radius: number;
  meanEdgeLength: number;
  vertexCount: number;
  triangleCount: number;
  /** The crease angle the mesh was split at (degrees), 0 when it was not split. */
  creaseAngle: number;
  creaseEdgeCount: number;
  prepareMilliseconds: number;
}

export type UnsmoothedGeometry = Omit<PreparedGeometry, 'smoothedNormals' | 'prepareMilliseconds'>;

export type GeometryResponse =
  | { type: 'progress'; jobId: number; stage: string; fraction: number }
  /** A prepare's first answer, before the smoothing: the app draws a plain frame with it. */
  | { type: 'unsmoothed'; jobId: number; geometry: UnsmoothedGeometry }
  /** Job `jobId` needs the arrays the Worker gave the app with prepare job `meshJob`'s 'unsmoothed'. */
  | { type: 'needMesh'; jobId: number; meshJob: number }
  /** Its last: the smoothed normals of the mesh sent as 'unsmoothed'. */
  | { type: 'prepared'; jobId: number; smoothedNormals: Float32Array; prepareMilliseconds: number }
  | { type: 'smoothed'; jobId: number; smoothing: SmoothingSetting; smoothedNormals: Float32Array; milliseconds: number }
  | { type: 'scaleNormals'; jobId: number; normals: Float32Array; milliseconds: number }
  /** Mean curvature x model radius per vertex, from the Rusinkiewicz tensor (pairs per vertex for 'sharpeningCurvatures'). */
  | { type: 'vertexCurvature'; jobId: number; curvature: Float32Array; milliseconds: number }
  | { type: 'error'; jobId: number; message: string };
