/** Draws the scene into an off-screen target, restoring the renderer. The clear is transparent unless a colour is given. */
import * as THREE from 'three';

export function renderInto(
  renderer: THREE.WebGLRenderer,
  scene: THREE.Scene,
  camera: THREE.Camera,
  target: THREE.WebGLRenderTarget,
  clearColor: THREE.Color | null = null,
): void {
  const previousTarget = renderer.getRenderTarget();
  const previousClear = renderer.getClearColor(new THREE.Color());
  const previousAlpha = renderer.getClearAlpha();
  const previousBackground = scene.background;
  try {
    scene.background = null;
    renderer.setRenderTarget(target);
    if (clearColor) renderer.setClearColor(clearColor, 1);
    else renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
  } finally {
    renderer.setRenderTarget(previousTarget);
    renderer.setClearColor(previousClear, previousAlpha);
    scene.background = previousBackground;
  }
}
