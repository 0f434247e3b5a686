/**
 * bigmesh-floor.html: three.js's own path for a big mesh, the floor `npm run bench` measures
 * the app's file loading against (issue 14, point 4). A file chosen in #ply-file is read,
 * parsed by PLYLoader, welded by BufferGeometryUtils.mergeVertices, given normals by
 * computeVertexNormals and drawn once with MeshPhongMaterial; a 1-pixel readPixels waits
 * for the draw to finish. window.bigMeshFloor holds the performance.now() of each stage's
 * end, from the input's change event on.
 */
import { DirectionalLight, Mesh, MeshPhongMaterial, PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { mergeVertices } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

export interface BigMeshFloorTimes {
  changed: number;
  read: number;
  parsed: number;
  merged: number;
  normals: number;
  drawn: number;
  vertexCount: number;
  triangleCount: number;
}

declare global {
  interface Window {
    bigMeshFloor?: BigMeshFloorTimes | { error: string };
  }
}

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const input = document.getElementById('ply-file') as HTMLInputElement;
const renderer = new WebGLRenderer({ canvas, antialias: true, powerPreference: 'high-performance' });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
const scene = new Scene();
const light = new DirectionalLight(0xffffff, 3);
light.position.set(1, 1, 2);
scene.add(light);
const camera = new PerspectiveCamera(35, canvas.clientWidth / canvas.clientHeight, 0.1, 100);
camera.position.set(0, 0, 6);

input.addEventListener('change', () => {
  const changed = performance.now();
  const file = input.files?.[0];
  if (!file) return;
  void (async () => {
    const buffer = await file.arrayBuffer();
    const read = performance.now();
    const geometry = new PLYLoader().parse(buffer);
    const parsed = performance.now();
    const merged = mergeVertices(geometry);
    geometry.dispose();
    const mergedAt = performance.now();
    merged.computeVertexNormals();
    const normals = performance.now();
    scene.add(new Mesh(merged, new MeshPhongMaterial({ color: 0xb0b0b0, shininess: 40 })));
    renderer.render(scene, camera);
    // A 1-pixel read-back waits for the draw (gl.finish returns at once on SwiftShader).
    const gl = renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    window.bigMeshFloor = {
      changed,
      read,
      parsed,
      merged: mergedAt,
      normals,
      drawn: performance.now(),
      vertexCount: merged.getAttribute('position').count,
      triangleCount: (merged.getIndex()?.count ?? 0) / 3,
    };
  })().catch((error: unknown) => (window.bigMeshFloor = { error: String(error) }));
});
