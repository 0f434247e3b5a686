/**
 * bench.html: the browser half of `npm run bench` (scripts/bench.mjs drives it through
 * `window.bench`). It builds the public ShadingApp on a canvas of a given size and, beside
 * it, a flat-colour floor: a trivial ShaderMaterial drawing the same welded mesh with the
 * same camera, renderer and clear. Frame times come from timeFrames (GPU timer query where
 * the context has one, else a readPixels-synced wall clock); cases are interleaved across
 * repetitions so drift hits all of them equally.
 */
import * as THREE from 'three';
import { ShadingApp } from '../app/ShadingApp.ts';
import { DEFAULT_SETTINGS } from '../settings/presets.ts';
import type { Settings } from '../settings/Settings.ts';
import { checkWebGL2 } from '../app/checkWebGL2.ts';
import { timeFrames, type TimingMethod } from '../report/frameTiming.ts';
import { builtinModel } from '../models/builtinModels.ts';
import { prepareMesh } from '../geometry/prepareMesh.ts';
import { parseObj } from '../loaders/parseObj.ts';
import type { IndexedMesh } from '../geometry/IndexedMesh.ts';
import { shaderVariant } from '../render/shaderVariant.ts';

/** One thing to time: a settings patch for the app, or the flat floor. */
export interface FrameCase {
  label: string;
  patch?: Partial<Settings>;
  floor?: boolean;
}

export interface CaseResult {
  label: string;
  /** Median frame time of each repetition (timeFrames: GPU timer query where available). */
  perRepetitionMs: number[];
  /** Cross-check per repetition: wall clock of `frames` back-to-back draws and one 1-pixel readPixels, divided by frames. */
  wallClockMs: number[];
  /** What the case actually drew, from renderer.info after its frames. */
  programName: string;
  attributes: string[];
}

export interface VariantSource {
  name: string;
  cacheKey: string;
  vertexChars: number;
  fragmentChars: number;
  vertexSource: string;
  fragmentSource: string;
}

export interface BenchApi {
  setup(width: number, height: number, settings: Partial<Settings>): Promise<{ renderer: string; drawingBuffer: [number, number] }>;
  loadObj(url: string, label: string): Promise<void>;
  modelInfo(): ReturnType<ShadingApp['modelInfo']> & { floorTriangles: number; coverage: number };
  timeCases(cases: FrameCase[], repetitions: number, frames: number): Promise<{ method: TimingMethod; results: CaseResult[] }>;
  variantSources(): VariantSource[];
  compileTimes(repetitions: number): Promise<{ name: string; medianMs: number; samplesMs: number[] }[]>;
  /**
   * Disposes the app: the GPU objects renderer.info counts before and after, and the frames
   * drawn after it was asked for one more.
   */
  dispose(): Promise<{ before: GpuCounts; after: GpuCounts; framesAfter: number }>;
  /** showingStill: the canvas shows the still frame, drawn once the view rests (counted in renderedEvents). */
  counters(): { renderedEvents: number; rendererFrames: number; rafCallbacks: number; showingStill: boolean };
  error: string | null;
}

interface GpuCounts {
  geometries: number;
  textures: number;
  programs: number;
}

declare global {
  interface Window {
    bench: BenchApi;
  }
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

// Instrumentation only: counts every requestAnimationFrame callback the page runs.
let rafCallbacks = 0;
const originalRaf = window.requestAnimationFrame.bind(window);
window.requestAnimationFrame = (callback) =>
  originalRaf((time) => {
    rafCallbacks++;
    callback(time);
  });

let app: ShadingApp | null = null;
let renderedEvents = 0;
const floorScene = new THREE.Scene();
const floorMesh = new THREE.Mesh(
  new THREE.BufferGeometry(),
  new THREE.ShaderMaterial({
    name: 'flat-colour-floor',
    vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
    fragmentShader: 'void main() { gl_FragColor = vec4(0.8, 0.5, 0.3, 1.0); }',
    side: THREE.DoubleSide,
  }),
);
floorMesh.frustumCulled = false;
floorScene.add(floorMesh);

const need = () => {
  if (!app) throw new Error('bench.setup() first');
  return app;
};

/** The floor draws the mesh the Worker prepares (same weld), placed as the app places it. */
function useFloorMesh(mesh: IndexedMesh): void {
  const prepared = prepareMesh(mesh.positions, mesh.indices, { sigma: 0, detailSigma: 0 });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(prepared.positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(prepared.indices, 1));
  floorMesh.geometry.dispose();
  floorMesh.geometry = geometry;
  const scale = need().get().modelScale;
  floorMesh.scale.setScalar(scale);
  floorMesh.position.set(-prepared.center[0], -prepared.center[1], -prepared.center[2]).multiplyScalar(scale);
}

function drawFloor(): void {
  const a = need();
  a.camera.updateMatrixWorld();
  a.renderer.render(floorScene, a.camera);
}

let coverage = NaN;
async function measureCoverage(): Promise<void> {
  const image = await need().measure('color', 480, 270);
  let covered = 0;
  for (let i = 3; i < image.data.length; i += 4) if (image.data[i] > 0) covered++;
  coverage = covered / (image.width * image.height);
}

/** The material name ShadingMaterials gives the variant the app draws now. */
function currentVariantName(): string {
  return `shading[${shaderVariant(need().get()).key}]`;
}

const gpuCounts = (renderer: THREE.WebGLRenderer): GpuCounts => ({
  geometries: renderer.info.memory.geometries,
  textures: renderer.info.memory.textures,
  programs: renderer.info.programs?.length ?? 0,
});

const api: BenchApi = {
  error: checkWebGL2(),
  async dispose() {
    const disposed = need();
    const before = gpuCounts(disposed.renderer);
    disposed.dispose();
    const after = gpuCounts(disposed.renderer);
    const frames = renderedEvents;
    disposed.requestRender();
    await nextFrame();
    await nextFrame();
    app = null;
    return { before, after, framesAfter: renderedEvents - frames };
  },
  async setup(width, height, settings) {
    if (api.error) throw new Error(api.error);
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
    app = new ShadingApp(canvas, { ...DEFAULT_SETTINGS, ...settings });
    app.renderer.setPixelRatio(1);
    app.on('rendered', () => renderedEvents++);
    app.on('error', (message) => (api.error = message));
    await nextFrame();
    await nextFrame();
    await app.ready();
    const { model, tessellation } = app.get();
    if (!settings.model || settings.model === model) useFloorMesh(await builtinModel(model, tessellation));
    await measureCoverage();
    const gl = app.renderer.getContext();
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    const renderer = String(debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    const size = app.renderer.getDrawingBufferSize(new THREE.Vector2());
    return { renderer, drawingBuffer: [size.x, size.y] };
  },
  async loadObj(url, label) {
    const text = await (await fetch(url)).text();
    const mesh = parseObj(text);
    useFloorMesh(mesh);
    // loadTriangles transfers its arrays to the Worker, so it gets copies
    await need().loadTriangles(label, mesh.positions.slice(), mesh.indices.slice());
    await measureCoverage();
  },
  modelInfo() {
    const info = need().modelInfo();
    if (!info) throw new Error('no model');
    return { ...info, floorTriangles: (floorMesh.geometry.index?.count ?? 0) / 3, coverage };
  },
  async timeCases(cases, repetitions, frames) {
    const a = need();
    const gl = a.renderer.getContext() as WebGL2RenderingContext;
    const results: CaseResult[] = cases.map((c) => ({
      label: c.label,
      perRepetitionMs: [],
      wallClockMs: [],
      programName: '',
      attributes: [],
    }));
    let method: TimingMethod = 'readpixels-wall-clock';
    const pixel = new Uint8Array(4);
    for (let rep = 0; rep < repetitions; rep++) {
      // rotate the order each repetition so no case always runs first or last
      for (let k = 0; k < cases.length; k++) {
        const index = (k + rep) % cases.length;
        const c = cases[index];
        let draw: () => void;
        if (c.floor) draw = drawFloor;
        else {
          await a.set(c.patch ?? {});
          draw = () => a.drawNow();
        }
        const timing = await timeFrames(gl, draw, frames);
        method = timing.method;
        results[index].perRepetitionMs.push(timing.medianMilliseconds);
        const start = performance.now();
        for (let f = 0; f < frames; f++) draw();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        results[index].wallClockMs.push((performance.now() - start) / frames);
        if (rep === 0) {
          results[index].attributes = c.floor ? Object.keys(floorMesh.geometry.attributes).sort() : a.resources().attributes;
          results[index].programName = c.floor ? 'flat-colour-floor' : currentVariantName();
        }
      }
    }
    return { method, results };
  },
  variantSources() {
    const gl = need().renderer.getContext() as WebGL2RenderingContext;
    return (need().renderer.info.programs ?? []).map((program) => {
      const p = program as unknown as { name: string; cacheKey: string; program: WebGLProgram };
      const shaders = gl.getAttachedShaders(p.program) ?? [];
      let vertexSource = '';
      let fragmentSource = '';
      for (const shader of shaders) {
        const source = gl.getShaderSource(shader) ?? '';
        if (gl.getShaderParameter(shader, gl.SHADER_TYPE) === gl.VERTEX_SHADER) vertexSource = source;
        else fragmentSource = source;
      }
      return {
        name: p.name,
        cacheKey: p.cacheKey,
        vertexChars: vertexSource.length,
        fragmentChars: fragmentSource.length,
        vertexSource,
        fragmentSource,
      };
    });
  },
  async compileTimes(repetitions) {
    // A context of its own, and a unique comment in each source so no program cache
    // (ANGLE's, Chromium's GPU disk cache) can hand back an earlier compile.
    const fresh = document.createElement('canvas').getContext('webgl2');
    if (!fresh) throw new Error('no second WebGL2 context');
    const sources = api.variantSources();
    const samples = sources.map(() => [] as number[]);
    for (let rep = 0; rep < repetitions; rep++) {
      for (let i = 0; i < sources.length; i++) {
        const nonce = `\n// bench ${rep} ${i} ${Math.random()}\n`;
        const start = performance.now();
        const vertex = fresh.createShader(fresh.VERTEX_SHADER)!;
        const fragment = fresh.createShader(fresh.FRAGMENT_SHADER)!;
        fresh.shaderSource(vertex, sources[i].vertexSource + nonce);
        fresh.shaderSource(fragment, sources[i].fragmentSource + nonce);
        fresh.compileShader(vertex);
        fresh.compileShader(fragment);
        const program = fresh.createProgram()!;
        fresh.attachShader(program, vertex);
        fresh.attachShader(program, fragment);
        fresh.linkProgram(program);
        const linked = fresh.getProgramParameter(program, fresh.LINK_STATUS) as boolean;
        samples[i].push(performance.now() - start);
        if (!linked) throw new Error(`${sources[i].name} did not link: ${fresh.getProgramInfoLog(program)}`);
        fresh.deleteProgram(program);
        fresh.deleteShader(vertex);
        fresh.deleteShader(fragment);
      }
      await nextFrame();
    }
    fresh.getExtension('WEBGL_lose_context')?.loseContext();
    return sources.map((s, i) => ({ name: s.name, medianMs: median(samples[i]), samplesMs: samples[i] }));
  },
  counters() {
    return { renderedEvents, rendererFrames: need().renderer.info.render.frame, rafCallbacks, showingStill: need().showingStillFrame() };
  },
};
window.bench = api;
