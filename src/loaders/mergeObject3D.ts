/** Every triangle mesh of a three.js scene graph (OBJ groups, glTF scenes) as one mesh in world space. */
import { Matrix4, Vector3, type InstancedMesh, type Mesh, type Object3D } from 'three';
import { ModelLoadProblem } from './ModelLoadProblem.ts';
import { triangleCountProblem } from './limits.ts';
import type { RawMesh } from './rawMesh.ts';

/** All triangle meshes under `root`, in world space, as one mesh. */
export function mergeObject3D(root: Object3D, notes: string[], formatLabel: string): RawMesh {
  root.updateMatrixWorld(true);
  const meshes: Mesh[] = [];
  let lines = 0;
  let points = 0;
  root.traverse((object) => {
    const o = object as Object3D & { isMesh?: boolean; isLine?: boolean; isPoints?: boolean };
    if (o.isMesh) meshes.push(o as Mesh);
    else if (o.isLine) lines++;
    else if (o.isPoints) points++;
  });
  const usable = meshes.filter((m) => m.geometry.getAttribute('position') !== undefined);
  if (usable.length === 0) {
    if (lines || points) {
      const kinds = [lines ? `${lines} line object(s)` : '', points ? `${points} point object(s)` : ''].filter(Boolean).join(' and ');
      throw new ModelLoadProblem(`its ${formatLabel} content is ${kinds} only, with no faces, so there is no surface to shade`);
    }
    throw new ModelLoadProblem(`it has no faces: no triangle mesh in the ${formatLabel} content`);
  }
  if (lines || points) notes.push(`${lines + points} line or point objects were skipped`);

  const instancesOf = (m: Mesh) => ((m as InstancedMesh).isInstancedMesh ? (m as InstancedMesh).count : 1);
  const soup = usable.every((m) => m.geometry.getIndex() === null && instancesOf(m) === 1);
  let vertexTotal = 0;
  let cornerTotal = 0;
  for (const m of usable) {
    const position = m.geometry.getAttribute('position');
    const index = m.geometry.getIndex();
    const instances = instancesOf(m);
    vertexTotal += position.count * instances;
    cornerTotal += (index ? index.count : position.count - (position.count % 3)) * instances;
  }
  const limit = triangleCountProblem(cornerTotal / 3, 'its meshes have');
  if (limit) throw new ModelLoadProblem(limit);

  const positions = new Float32Array(vertexTotal * 3);
  const indices = soup ? null : new Uint32Array(cornerTotal);
  const vertex = new Vector3();
  const matrix = new Matrix4();
  const instanceMatrix = new Matrix4();
  let vertexOffset = 0;
  let cornerOffset = 0;
  for (const m of usable) {
    const position = m.geometry.getAttribute('position');
    const index = m.geometry.getIndex();
    for (let instance = 0; instance < instancesOf(m); instance++) {
      matrix.copy(m.matrixWorld);
      if ((m as InstancedMesh).isInstancedMesh) {
        (m as InstancedMesh).getMatrixAt(instance, instanceMatrix);
        matrix.multiply(instanceMatrix);
      }
      const identity = matrix.equals(IDENTITY);
      for (let i = 0; i < position.count; i++) {
        vertex.fromBufferAttribute(position, i);
        if (!identity) vertex.applyMatrix4(matrix);
        const o = 3 * (vertexOffset + i);
        positions[o] = vertex.x;
        positions[o + 1] = vertex.y;
        positions[o + 2] = vertex.z;
      }
      if (indices) {
        if (index) {
          for (let i = 0; i < index.count; i++) indices[cornerOffset + i] = index.getX(i) + vertexOffset;
          cornerOffset += index.count;
        } else {
          const corners = position.count - (position.count % 3);
          for (let i = 0; i < corners; i++) indices[cornerOffset + i] = vertexOffset + i;
          cornerOffset += corners;
        }
      }
      vertexOffset += position.count;
    }
    m.geometry.dispose();
  }
  return { positions, indices, meshCount: usable.length };
}

const IDENTITY = new Matrix4();
