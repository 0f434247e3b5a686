/**
 * The vertex attributes of the shown mesh's one BufferGeometry: index, position and normal
 * are uploaded once per mesh, a derived attribute (smoothed normals, vertex curvatures)
 * only when it is added, and its GPU buffer is deleted when it is taken off.
 */
import * as THREE from 'three';
import type { UnsmoothedGeometry } from '../workers/geometryProtocol.ts';
import { MAX_EXAGGERATED_SCALES } from '../settings/modes.ts';

type GeometryAttribute = THREE.BufferGeometry['attributes'][string];

/** The optional attributes the shader variants read, by name; null: not wanted now. */
export interface DerivedAttributes {
  smoothNormal: Float32Array | null;
  smoothNormalLeft: Float32Array | null;
  vertexCurvature: Float32Array | null;
  /** Per vertex the pair K(n_b), K(n_s) (or K(n), K(n'_v)) a side's n' reads. */
  sharpeningCurvature: Float32Array | null;
  sharpeningCurvatureLeft: Float32Array | null;
  /** Exaggerated shading's normals per scale (scaleNormal0.., scaleNormalLeft0..); empty when not shown. */
  scaleNormals: readonly Float32Array[];
  scaleNormalsLeft: readonly Float32Array[];
}

/** Names of the per-scale attributes: as many as the shader may read (MAX_EXAGGERATED_SCALES). */
function scaleAttributes(prefix: string, arrays: readonly Float32Array[]): [string, Float32Array | null][] {
  return Array.from({ length: MAX_EXAGGERATED_SCALES }, (_, i) => [`${prefix}${i}`, arrays[i] ?? null]);
}

/**
 * Gives `geometry` the mesh's base attributes (once) and exactly the derived ones wanted.
 * Two names over the same array share one BufferAttribute (one buffer).
 */
export function syncGeometryAttributes(
  geometry: THREE.BufferGeometry,
  mesh: Pick<UnsmoothedGeometry, 'indices' | 'positions' | 'shadingNormals'>,
  wanted: DerivedAttributes,
): void {
  if (!geometry.index) {
    geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
    geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(mesh.shadingNormals, 3));
  }
  const removed = new Set<GeometryAttribute>();
  const { scaleNormals, scaleNormalsLeft, ...single } = wanted;
  const entries: [string, Float32Array | null][] = [
    ...(Object.entries(single) as [string, Float32Array | null][]),
    ...scaleAttributes('scaleNormal', scaleNormals),
    ...scaleAttributes('scaleNormalLeft', scaleNormalsLeft),
  ];
  for (const [name, array] of entries) {
    const present = geometry.getAttribute(name);
    if ((present?.array ?? null) === array) continue;
    if (present) {
      geometry.deleteAttribute(name);
      removed.add(present);
    }
    if (!array) continue;
    const sharing = Object.values(geometry.attributes).find((attribute) => attribute.array === array);
    geometry.setAttribute(name, sharing ?? new THREE.BufferAttribute(array, itemSizeOf(name)));
  }
  for (const attribute of Object.values(geometry.attributes)) removed.delete(attribute); // still read under another name
  if (removed.size > 0) freeAttributeBuffers(geometry, [...removed]);
}

/** Normals are xyz; the sharpening curvatures are pairs (MeshResources.vertexCurvatures); K(n) is one value. */
function itemSizeOf(name: string): number {
  if (name.startsWith('smoothNormal') || name.startsWith('scaleNormal')) return 3;
  return name.startsWith('sharpeningCurvature') ? 2 : 1;
}

/**
 * Deletes the GPU buffers of attributes just taken off `geometry`, and only those.
 * three r187 deletes buffers only when a geometry it has drawn is disposed: the dispose
 * listener it added then (WebGLGeometries.get) removes the buffers of the index and the
 * attributes the geometry holds at that moment (destroyGeometry -> WebGLAttributes.remove),
 * and releases the geometry's vertex array objects (WebGLBindingStates
 * .releaseStatesOfGeometry). So for the length of one dispose the geometry holds only the
 * removed attributes. Its index, position and normal keep their buffers; at the next draw
 * three registers the geometry again and builds a new VAO from those cached buffers, which
 * uploads nothing (WebGLAttributes.update only uploads a new or changed attribute).
 */
function freeAttributeBuffers(geometry: THREE.BufferGeometry, removed: GeometryAttribute[]): void {
  const { index, attributes } = geometry;
  geometry.index = null;
  geometry.attributes = Object.fromEntries(removed.map((attribute, i) => [`removed${i}`, attribute]));
  try {
    geometry.dispose();
  } finally {
    geometry.index = index;
    geometry.attributes = attributes;
  }
}
