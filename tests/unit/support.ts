/**
 * Shared helpers for the geometry unit tests: locating the scanned models, a seeded
 * random generator, triangle-soup conversion and normal-field statistics.
 */

import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { IndexedMesh } from '../../src/geometry/IndexedMesh.ts';
import { parseObj } from '../../src/loaders/parseObj.ts';

const repositoryRoot = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

/** Folder of the scanned test meshes: $MODELS_DIR, else ../shared/models beside the repo. */
export const modelsDir = resolve(repositoryRoot, process.env.MODELS_DIR ?? '../shared/models');

/** Path of a model in modelsDir, or null when the file is absent (tests then skip). */
export function modelPath(fileName: string): string | null {
  const path = resolve(modelsDir, fileName);
  return existsSync(path) ? path : null;
}

export function missingModelMessage(fileName: string): string {
  return `${fileName} not found in ${modelsDir} (set MODELS_DIR to the folder of the scanned models)`;
}

export function loadObj(path: string): IndexedMesh {
  return parseObj(readFileSync(path, 'utf8'));
}

/** Deterministic PRNG in [0, 1) so that randomised tests are reproducible (the noisy surfaces' own). */
export { seededRandom } from '../../src/models/surfaceNoise.ts';

/** The non-indexed triangle soup of a mesh: every triangle gets its own 3 vertices. */
export function toTriangleSoup(mesh: IndexedMesh): Float32Array {
  const soup = new Float32Array(mesh.indices.length * 3);
  for (let corner = 0; corner < mesh.indices.length; corner++) {
    const v = mesh.indices[corner] * 3;
    soup[corner * 3] = mesh.positions[v];
    soup[corner * 3 + 1] = mesh.positions[v + 1];
    soup[corner * 3 + 2] = mesh.positions[v + 2];
  }
  return soup;
}

/** Angles in degrees between corresponding unit vectors of two normal fields. */
export function angleStatsDegrees(a: Float32Array, b: Float32Array): { mean: number; max: number } {
  let sum = 0;
  let max = 0;
  const count = a.length / 3;
  for (let o = 0; o < a.length; o += 3) {
    const cosine =
      (a[o] * b[o] + a[o + 1] * b[o + 1] + a[o + 2] * b[o + 2]) /
      (Math.hypot(a[o], a[o + 1], a[o + 2]) * Math.hypot(b[o], b[o + 1], b[o + 2]));
    const angle = (Math.acos(Math.min(1, Math.max(-1, cosine))) * 180) / Math.PI;
    sum += angle;
    if (angle > max) max = angle;
  }
  return { mean: sum / count, max };
}

/** Mean over vertices of |n − n_s|, the magnitude of the unsharp-masking detail term. */
export function meanDifferenceLength(shadingNormals: Float32Array, smoothedNormals: Float32Array): number {
  let sum = 0;
  for (let o = 0; o < shadingNormals.length; o += 3) {
    sum += Math.hypot(
      shadingNormals[o] - smoothedNormals[o],
      shadingNormals[o + 1] - smoothedNormals[o + 1],
      shadingNormals[o + 2] - smoothedNormals[o + 2],
    );
  }
  return sum / (shadingNormals.length / 3);
}

/** True when every component is finite and every vector has unit length (± tolerance). */
export function allUnitAndFinite(normals: Float32Array, tolerance = 1e-5): boolean {
  for (let o = 0; o < normals.length; o += 3) {
    const length = Math.hypot(normals[o], normals[o + 1], normals[o + 2]);
    if (!Number.isFinite(length) || Math.abs(length - 1) > tolerance) return false;
  }
  return true;
}
