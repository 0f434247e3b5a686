/** The directional light, from azimuth/elevation in degrees, as a view-space unit vector. */
import * as THREE from 'three';

/** Azimuth 0 looks along +z (towards the viewer when relative to the camera); +90 is +x. */
export function directionFromAngles(azimuthDegrees: number, elevationDegrees: number, target = new THREE.Vector3()): THREE.Vector3 {
  const azimuth = THREE.MathUtils.degToRad(azimuthDegrees);
  const elevation = THREE.MathUtils.degToRad(elevationDegrees);
  return target.set(Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.cos(azimuth));
}

/** With followsCamera the angles are relative to the view; otherwise to the world. */
export function viewSpaceLightDirection(
  azimuthDegrees: number,
  elevationDegrees: number,
  followsCamera: boolean,
  camera: THREE.Camera,
  target = new THREE.Vector3(),
): THREE.Vector3 {
  directionFromAngles(azimuthDegrees, elevationDegrees, target);
  if (!followsCamera) target.transformDirection(camera.matrixWorldInverse);
  return target;
}
