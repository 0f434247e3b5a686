/**
 * measure('triangle'): per pixel, the id of the triangle it shows and its view depth.
 * Draws a de-indexed copy of the mesh (built for this one read-back, then disposed) in a
 * scene of its own, with the model mesh's transform and the view's camera; the model mesh
 * is not touched.
 */
import * as THREE from 'three';
import { deindexTriangles } from '../geometry/deindexTriangles.ts';
import { renderToFloatImage, type FloatImage } from './FloatReadback.ts';
import { TRIANGLE_ID_FRAGMENT_SHADER, TRIANGLE_ID_VERTEX_SHADER } from './passShaderSource.ts';

export interface TriangleIdSource {
  positions: Float32Array;
  indices: Uint32Array;
}

/** RGBA32F: (triangle id, view depth / modelRadius, 0, 1), alpha 0 where no triangle is drawn. */
export function renderTriangleIdImage(
  renderer: THREE.WebGLRenderer,
  camera: THREE.Camera,
  /** The model as drawn: its world transform places the copy. */
  mesh: THREE.Object3D,
  source: TriangleIdSource,
  modelRadius: number,
  width: number,
  height: number,
): FloatImage {
  const soup = deindexTriangles(source.positions, source.indices);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(soup.positions, 3));
  geometry.setAttribute('triangleId', new THREE.BufferAttribute(soup.triangleIds, 1));
  const material = new THREE.ShaderMaterial({
    name: 'triangle-id',
    glslVersion: THREE.GLSL3,
    vertexShader: TRIANGLE_ID_VERTEX_SHADER,
    fragmentShader: TRIANGLE_ID_FRAGMENT_SHADER,
    uniforms: { modelRadius: { value: modelRadius } },
    side: THREE.DoubleSide,
  });
  const copy = new THREE.Mesh(geometry, material);
  mesh.updateWorldMatrix(true, false);
  mesh.matrixWorld.decompose(copy.position, copy.quaternion, copy.scale);
  const scene = new THREE.Scene().add(copy);
  try {
    return renderToFloatImage(renderer, scene, camera, width, height);
  } finally {
    geometry.dispose();
    material.dispose();
  }
}
