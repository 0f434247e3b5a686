/**
 * The up-axis setting as a rotation of the model: the chosen axis of the mesh is turned
 * onto the world's +Y, about which the camera orbits. The mesh data are not changed.
 * +Z up becomes (x, y, z) -> (x, z, -y), Blender's Z-up to glTF's Y-up: a Z-up model's
 * front (-Y) then faces the default camera (+Z).
 */
import * as THREE from 'three';
import type { UpAxis } from '../settings/Settings.ts';

const AXIS_VECTORS: Record<UpAxis, [number, number, number]> = {
  y: [0, 1, 0],
  '-y': [0, -1, 0],
  z: [0, 0, 1],
  '-z': [0, 0, -1],
  x: [1, 0, 0],
  '-x': [-1, 0, 0],
};
const WORLD_UP = new THREE.Vector3(0, 1, 0);

export function upAxisRotation(axis: UpAxis, target = new THREE.Quaternion()): THREE.Quaternion {
  // -Y is turned half way round Z (setFromUnitVectors' choice), so its front still faces the camera
  return target.setFromUnitVectors(new THREE.Vector3(...AXIS_VECTORS[axis]), WORLD_UP);
}
