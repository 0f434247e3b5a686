/**
 * Links the programs of the first frames while the Worker prepares the model:
 * renderer.compileAsync where the context has KHR_parallel_shader_compile (the driver
 * links in parallel). Without it (SwiftShader) compileAsync only warns and links anyway, so
 * the programs are linked in the next task instead, and the requested one is then drawn
 * into one pixel at the start of the next frame (which covers it): SwiftShader builds a
 * program's machine code at its first draw, which otherwise held the final frame back by
 * 100-300 ms (`node scripts/benchStartup.mjs --stages`). The plain program's first draw is
 * the first picture itself. Nothing waits on it; a failure shows at the first draw.
 */
import * as THREE from 'three';
import type { ShadingMaterials } from './ShadingMaterials.ts';
import { shaderVariant, type ShaderVariant } from './shaderVariant.ts';
import type { Settings } from '../settings/Settings.ts';
import { plainCounterpart } from '../settings/modes.ts';

/**
 * The programs of the first frames: plain until n_s arrives, then the requested one (the
 * Worker sends the vertex curvatures a mode needs before n_s, so no screen-space stand-in
 * comes between).
 */
export function firstFrameVariants(settings: Settings): ShaderVariant[] {
  return [shaderVariant({ ...settings, mode: plainCounterpart(settings.mode) }), shaderVariant(settings)];
}

/**
 * The optional vertex attributes a variant reads and their item sizes, as MeshResources.attach
 * gives them to the model (app/geometryAttributes.ts); exaggerated shading's scale normals
 * are left out (not a first frame's).
 */
function attributesRead(variant: ShaderVariant): [name: string, itemSize: number][] {
  const read: [string, number][] = [];
  if (variant.needsSmoothedNormal && !variant.readsLeftSmoothedNormal) read.push(['smoothNormal', 3]);
  if (variant.readsLeftSmoothedNormal) read.push(['smoothNormalLeft', 3]);
  if (variant.needsVertexCurvature && variant.readsShadingCurvature) read.push(['vertexCurvature', 1]);
  if (variant.needsVertexCurvature && variant.sharpeningCurvature)
    read.push([variant.readsLeftSharpeningCurvature ? 'sharpeningCurvatureLeft' : 'sharpeningCurvature', 2]);
  return read;
}

export interface EarlyPrograms {
  /** At the start of a frame: the first draw of the programs linked early, if not yet done. */
  drawPending(): void;
  /** They are still being linked, in the task after compileEarly (a frame with no model can wait for them). */
  readonly linking: boolean;
}

export function compileEarly(
  renderer: THREE.WebGLRenderer,
  camera: THREE.Camera,
  materials: ShadingMaterials,
  variants: readonly ShaderVariant[],
  contextLost: () => boolean,
  requestFrame: () => void,
): EarlyPrograms {
  const scene = new THREE.Scene();
  const firstDraws = new THREE.Scene();
  // three's program key reads which of position and normal a geometry has; one triangle for the first draw
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array([-1, -1, 0, 1, -1, 0, 0, 1, 0]), 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), 3));
  for (const variant of new Map(variants.map((v) => [v.key, v])).values())
    if (materials.canMake(variant)) scene.add(new THREE.Mesh(geometry, materials.material(variant))); // else it comes with the late chunk
  const requested = variants[variants.length - 1];
  // the first draw with the attributes the model will have: SwiftShader builds its vertex
  // routine per attribute layout, and without them the final frame built it again (340-430
  // ms of a cold ready(), node scripts/benchStartup.mjs --stages)
  const drawGeometry = geometry.clone();
  for (const [name, itemSize] of attributesRead(requested))
    drawGeometry.setAttribute(name, new THREE.BufferAttribute(new Float32Array(3 * itemSize), itemSize));
  if (materials.canMake(requested)) firstDraws.add(new THREE.Mesh(drawGeometry, materials.material(requested)));
  let firstDrawPending = false;
  let linking = false;
  if (renderer.extensions.has('KHR_parallel_shader_compile'))
    renderer.compileAsync(scene, camera).then(
      () => performance.mark('shading: programs compiled'),
      () => undefined,
    );
  else {
    linking = true;
    setTimeout(() => {
      linking = false;
      if (contextLost()) return requestFrame();
      renderer.compile(scene, camera);
      waitForLinks(renderer);
      performance.mark('shading: programs compiled');
      firstDrawPending = true;
      requestFrame();
    }, 0);
  }
  return {
    get linking() {
      return linking;
    },
    drawPending() {
      if (!firstDrawPending) return;
      firstDrawPending = false;
      if (contextLost()) return;
      renderer.setScissorTest(true);
      renderer.setScissor(0, 0, 1, 1);
      renderer.render(firstDraws, camera);
      renderer.setScissorTest(false);
      geometry.dispose(); // its buffers; the programs stay with their materials
      drawGeometry.dispose();
      performance.mark('shading: programs drawn');
    },
  };
}

/**
 * Reads each linked program's uniforms and attributes now (three reads them at a program's
 * first draw): the reads wait for the GPU process to finish linking, and they wait here,
 * beside the Worker, instead of in a frame, where they also waited for whatever the GPU
 * process had queued before them (20-90 ms of the first picture on SwiftShader).
 */
function waitForLinks(renderer: THREE.WebGLRenderer): void {
  for (const program of (renderer.info.programs ?? []) as unknown as { getUniforms(): unknown; getAttributes(): unknown }[]) {
    program.getUniforms();
    program.getAttributes();
  }
}
