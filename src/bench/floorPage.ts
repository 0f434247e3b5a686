/**
 * floor.html: the start-up floor `npm run bench` measures the app against (issue 14). A
 * bare three.js page built by the same Vite and served the same way: a WebGLRenderer, an
 * 80,000-triangle sphere with MeshPhongMaterial, one directional light, drawn once. When
 * the draw call has been issued it sets window.floorDone (performance.now()) and the
 * 'first-model-frame' mark, the same mark the app sets on its first frame of the model.
 */
import { DirectionalLight, Mesh, MeshPhongMaterial, PerspectiveCamera, Scene, SphereGeometry, WebGLRenderer } from 'three';

declare global {
  interface Window {
    floorDone?: number;
  }
}

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const renderer = new WebGLRenderer({ canvas, antialias: true, powerPreference: 'high-performance' });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
const scene = new Scene();
// 2 x 200 x (201 - 1) = 80,000 triangles
const sphere = new Mesh(new SphereGeometry(1, 200, 201), new MeshPhongMaterial({ color: 0xb0b0b0, shininess: 40 }));
scene.add(sphere);
const light = new DirectionalLight(0xffffff, 3);
light.position.set(1, 1, 2);
scene.add(light);
const camera = new PerspectiveCamera(35, canvas.clientWidth / canvas.clientHeight, 0.1, 100);
camera.position.set(0, 0, 4);
renderer.render(scene, camera);
performance.mark('first-model-frame');
window.floorDone = performance.now();
