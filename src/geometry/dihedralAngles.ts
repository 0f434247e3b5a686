/**
 * Dihedral angles of a triangle mesh: at an edge shared by two triangles, the angle between
 * their unit normals (0 degrees where the surface is flat across the edge, 90 at the edge
 * of a cube). It is what a crease angle is compared with (splitCreases.ts) and what
 * `npm run measure:creases` histograms.
 *
 * Both triangles' normals are taken with the edge's orientation: where the two triangles
 * run along the shared edge in the same direction (inconsistently oriented faces), the
 * second normal is flipped, so the angle is that of the fold, not of the winding.
 * An edge next to a zero-area triangle has no angle (NaN).
 */

import type { IndexedMesh } from './IndexedMesh.ts';
import { releaseBuffers } from './releaseBuffers.ts';
import { faceCross } from './faceCross.ts';

/** The triangles around each vertex, in compressed sparse row form. */
export interface VertexTriangles {
  /** Length vertexCount + 1: the triangles of vertex v are triangles[offsets[v] .. offsets[v + 1]). */
  offsets: Uint32Array;
  triangles: Uint32Array;
}

export function buildVertexTriangles(mesh: IndexedMesh): VertexTriangles {
  const vertexCount = Math.floor(mesh.positions.length / 3);
  const { indices } = mesh;
  const cornerCount = indices.length - (indices.length % 3);
  const offsets = new Uint32Array(vertexCount + 1);
  for (let c = 0; c < cornerCount; c++) offsets[indices[c] + 1]++;
  for (let v = 0; v < vertexCount; v++) offsets[v + 1] += offsets[v];
  const triangles = new Uint32Array(cornerCount);
  const fill = offsets.slice(0, vertexCount);
  for (let c = 0; c < cornerCount; c++) triangles[fill[indices[c]]++] = Math.floor(c / 3);
  releaseBuffers(fill);
  return { offsets, triangles };
}

/** Unit face normals as xyz triples; (0, 0, 0) for a zero-area triangle. */
export function computeFaceNormals(mesh: IndexedMesh): Float64Array {
  const triangleCount = Math.floor(mesh.indices.length / 3);
  const normals = new Float64Array(triangleCount * 3);
  const cross = new Float64Array(3);
  for (let t = 0; t < triangleCount; t++) {
    const length = Math.sqrt(faceCross(mesh, t, cross));
    if (!(length > 0)) continue;
    normals[t * 3] = cross[0] / length;
    normals[t * 3 + 1] = cross[1] / length;
    normals[t * 3 + 2] = cross[2] / length;
  }
  return normals;
}

/** True when triangle t runs from v to w (w follows v in its corner order). */
function runsFromTo(indices: Uint32Array, t: number, v: number, w: number): boolean {
  const a = indices[t * 3],
    b = indices[t * 3 + 1],
    c = indices[t * 3 + 2];
  return (a === v && b === w) || (b === v && c === w) || (c === v && a === w);
}

/**
 * The cosine of the dihedral angle between triangles t1 and t2, which share the edge
 * (v, w); NaN when either has zero area. Cheaper than the angle, for comparing with a threshold.
 */
export function dihedralCosine(indices: Uint32Array, faceNormals: Float64Array, t1: number, t2: number, v: number, w: number): number {
  const o1 = t1 * 3,
    o2 = t2 * 3;
  const x1 = faceNormals[o1],
    y1 = faceNormals[o1 + 1],
    z1 = faceNormals[o1 + 2];
  const x2 = faceNormals[o2],
    y2 = faceNormals[o2 + 1],
    z2 = faceNormals[o2 + 2];
  if ((x1 === 0 && y1 === 0 && z1 === 0) || (x2 === 0 && y2 === 0 && z2 === 0)) return NaN;
  const dot = x1 * x2 + y1 * y2 + z1 * z2;
  return runsFromTo(indices, t1, v, w) === runsFromTo(indices, t2, v, w) ? -dot : dot;
}

/**
 * The angle in degrees between triangles t1 and t2, which share the edge (v, w); NaN when
 * either has zero area.
 */
export function dihedralAngleDegrees(
  indices: Uint32Array,
  faceNormals: Float64Array,
  t1: number,
  t2: number,
  v: number,
  w: number,
): number {
  const x1 = faceNormals[t1 * 3],
    y1 = faceNormals[t1 * 3 + 1],
    z1 = faceNormals[t1 * 3 + 2];
  let x2 = faceNormals[t2 * 3],
    y2 = faceNormals[t2 * 3 + 1],
    z2 = faceNormals[t2 * 3 + 2];
  if ((x1 === 0 && y1 === 0 && z1 === 0) || (x2 === 0 && y2 === 0 && z2 === 0)) return NaN;
  // Consistent neighbours run along their shared edge in opposite directions.
  if (runsFromTo(indices, t1, v, w) === runsFromTo(indices, t2, v, w)) {
    x2 = -x2;
    y2 = -y2;
    z2 = -z2;
  }
  const crossX = y1 * z2 - z1 * y2,
    crossY = z1 * x2 - x1 * z2,
    crossZ = x1 * y2 - y1 * x2;
  // atan2 stays accurate near 0 and 180 degrees, where acos of the dot product does not.
  return (Math.atan2(Math.sqrt(crossX * crossX + crossY * crossY + crossZ * crossZ), x1 * x2 + y1 * y2 + z1 * z2) * 180) / Math.PI;
}

export interface EdgeAngleSurvey {
  /** The dihedral angle (degrees) of every edge shared by exactly two triangles; NaN next to a zero-area triangle. */
  angles: Float64Array;
  /** Edges of one triangle only (holes, open borders). */
  boundaryEdges: number;
  /** Edges of three or more triangles. */
  nonManifoldEdges: number;
}

/**
 * Calls `onEdge(t1, t2, v, w)` for every edge (v, w) shared by exactly two triangles, each
 * edge once, and counts the others.
 */
function walkEdges(
  mesh: IndexedMesh,
  onEdge: (t1: number, t2: number, v: number, w: number) => void,
): { boundaryEdges: number; nonManifoldEdges: number } {
  const { indices } = mesh;
  const { offsets, triangles } = buildVertexTriangles(mesh);
  const vertexCount = offsets.length - 1;
  let boundaryEdges = 0,
    nonManifoldEdges = 0;
  // Per vertex v, the triangles of each edge (v, w > v): counted through a "last seen by v" stamp.
  const stamp = new Int32Array(vertexCount).fill(-1);
  const firstTriangle = new Uint32Array(vertexCount);
  const triangleCount = new Uint32Array(vertexCount);
  const secondTriangle = new Uint32Array(vertexCount);
  let maxFan = 0;
  for (let v = 0; v < vertexCount; v++) maxFan = Math.max(maxFan, offsets[v + 1] - offsets[v]);
  const touched = new Uint32Array(2 * maxFan);
  for (let v = 0; v < vertexCount; v++) {
    let touchedCount = 0;
    for (let s = offsets[v]; s < offsets[v + 1]; s++) {
      const t = triangles[s];
      for (let c = 0; c < 3; c++) {
        const w = indices[t * 3 + c];
        if (w <= v) continue;
        if (stamp[w] !== v) {
          stamp[w] = v;
          firstTriangle[w] = t;
          triangleCount[w] = 1;
          touched[touchedCount++] = w;
        } else {
          if (triangleCount[w] === 1) secondTriangle[w] = t;
          triangleCount[w]++;
        }
      }
    }
    for (let i = 0; i < touchedCount; i++) {
      const w = touched[i];
      if (triangleCount[w] === 1) boundaryEdges++;
      else if (triangleCount[w] > 2) nonManifoldEdges++;
      else onEdge(firstTriangle[w], secondTriangle[w], v, w);
    }
  }
  releaseBuffers(offsets, triangles, stamp, firstTriangle, triangleCount, secondTriangle, touched);
  return { boundaryEdges, nonManifoldEdges };
}

/** The dihedral angle of every interior edge, each edge once. */
export function surveyEdgeAngles(mesh: IndexedMesh): EdgeAngleSurvey {
  const { indices } = mesh;
  const faceNormals = computeFaceNormals(mesh);
  // Each edge is found from its smaller vertex, so there are at most as many as corners.
  const angles = new Float64Array(indices.length);
  let angleCount = 0;
  const { boundaryEdges, nonManifoldEdges } = walkEdges(mesh, (t1, t2, v, w) => {
    angles[angleCount++] = dihedralAngleDegrees(indices, faceNormals, t1, t2, v, w);
  });
  const found = angles.slice(0, angleCount);
  releaseBuffers(faceNormals, angles);
  return { angles: found, boundaryEdges, nonManifoldEdges };
}

/**
 * How many interior edges have a dihedral angle above `sharperDegrees`, and how many one in
 * (bandDegrees, sharperDegrees]; edges next to a zero-area triangle count in neither. The
 * same counts surveyEdgeAngles gives, from cosines (no angle array, no atan2): what the
 * automatic crease choice needs on every model the app loads.
 */
export function countEdgesAbove(mesh: IndexedMesh, sharperDegrees: number, bandDegrees: number): { sharper: number; band: number } {
  const { indices } = mesh;
  const cosSharper = Math.cos((sharperDegrees * Math.PI) / 180);
  const cosBand = Math.cos((bandDegrees * Math.PI) / 180);
  let sharper = 0,
    band = 0;
  // Face normals are formed per edge, not stored: a 2M-triangle mesh's would be 48 MB (issue 14).
  const first = new Float64Array(3),
    second = new Float64Array(3);
  walkEdges(mesh, (t1, t2, v, w) => {
    const squared1 = faceCross(mesh, t1, first),
      squared2 = faceCross(mesh, t2, second);
    if (!(squared1 > 0) || !(squared2 > 0)) return; // no angle next to a zero-area triangle
    // two square roots: their product stays finite for any float32 positions, the squares' need not
    const dot = (first[0] * second[0] + first[1] * second[1] + first[2] * second[2]) / (Math.sqrt(squared1) * Math.sqrt(squared2));
    const cosine = runsFromTo(indices, t1, v, w) === runsFromTo(indices, t2, v, w) ? -dot : dot;
    if (cosine < cosSharper) sharper++;
    else if (cosine < cosBand) band++;
  });
  return { sharper, band };
}
