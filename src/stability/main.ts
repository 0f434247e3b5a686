/**
 * stability.html: the GPU stability harness page. Exposes `window.stability` for the
 * Playwright tests (tests/e2e/stability.spec.ts) and draws G(delta, P) from the real
 * chunk next to the naive formula, so a person can see the same thing.
 */
import { GpuHarness, KERNELS, kernelSource, type KernelRequest, type UniformValue } from './gpuHarness.ts';
import { ShadingMaterials } from '../render/ShadingMaterials.ts';
import { DEFAULT_SETTINGS } from '../settings/presets.ts';
import type { Settings } from '../settings/Settings.ts';
import { ShadingApp } from '../app/ShadingApp.ts';
import { validatePatch } from '../settings/validateSettings.ts';
import { frameStats, type FrameStats } from './frameStats.ts';

export type { FrameStats };

export interface StabilityResult {
  count: number;
  width: number;
  height: number;
  /** 4 floats per sample, in sample order (NaN and Infinity preserved). */
  data: number[];
}

export interface StabilityApi {
  info(): ReturnType<GpuHarness['info']>;
  kernels(): string[];
  /** The app's uniform values for a settings patch (defaults otherwise), as plain numbers. */
  uniformsFor(patch?: Partial<Settings>): Record<string, UniformValue>;
  /** Evaluates a kernel; uniforms default to uniformsFor() (the app's defaults). */
  evaluate(request: KernelRequest): StabilityResult;
  source(request: Pick<KernelRequest, 'kernel' | 'defines' | 'precision'>): string;
  /** The real viewer (ShadingApp) on this page's second canvas, for meshes built by tests. */
  viewer: {
    /** Prepares and shows a mesh (as a file would be); rejects with the app's message. */
    load(positions: ArrayLike<number>, indices: ArrayLike<number> | null): Promise<ReturnType<ShadingApp['modelInfo']>>;
    set(patch: Partial<Settings>): Promise<void>;
    /** measure('color') of the current view, reduced to counts. */
    measureColor(width?: number, height?: number): Promise<FrameStats>;
  };
}

declare global {
  interface Window {
    stability: StabilityApi;
  }
}

function uniformsFor(patch: Partial<Settings> = {}): Record<string, UniformValue> {
  const materials = new ShadingMaterials();
  materials.update({ ...DEFAULT_SETTINGS, ...patch });
  const plain: Record<string, UniformValue> = {};
  for (const [name, uniform] of Object.entries(materials.uniformsOf('right'))) {
    const value: unknown = uniform.value;
    if (typeof value === 'number' || typeof value === 'boolean') plain[name] = value;
    else if (Array.isArray(value)) plain[name] = value.flatMap((v: { toArray(): number[] }) => v.toArray());
    else if (value && typeof (value as { toArray?: unknown }).toArray === 'function')
      plain[name] = (value as { toArray(): number[] }).toArray();
  }
  return plain;
}

let viewerApp: ShadingApp | null = null;
function viewer(): ShadingApp {
  if (!viewerApp) {
    const canvas = document.getElementById('stability-viewer') as HTMLCanvasElement;
    canvas.hidden = false;
    viewerApp = new ShadingApp(canvas, { ...DEFAULT_SETTINGS, model: 'sphere' });
  }
  return viewerApp;
}

function start(): void {
  const infoLine = document.getElementById('stability-info')!;
  let harness: GpuHarness;
  try {
    harness = new GpuHarness();
  } catch (error) {
    infoLine.textContent = `cannot run: ${error instanceof Error ? error.message : String(error)}`;
    return;
  }
  const defaults = uniformsFor();
  const api: StabilityApi = {
    info: () => harness.info(),
    kernels: () => [...KERNELS.keys()],
    uniformsFor,
    evaluate: (request) => {
      const result = harness.evaluate({ ...request, uniforms: { ...defaults, ...request.uniforms } });
      return { count: result.count, width: result.width, height: result.height, data: Array.from(result.data) };
    },
    source: kernelSource,
    viewer: {
      load: async (positions, indices) => {
        const app = viewer();
        await app.loadTriangles('test mesh', Float32Array.from(positions), indices === null ? null : Uint32Array.from(indices));
        return app.modelInfo();
      },
      set: (patch) => viewer().set(validatePatch(patch, (message) => console.warn(`[stability] ${message}`))),
      measureColor: async (width, height) => frameStats((await viewer().measure('color', width, height)).data),
    },
  };
  window.stability = api;

  const info = harness.info();
  infoLine.textContent = `${info.renderer}; fragment highp: ${info.fragmentHighp.precision} bits, range 2^±${info.fragmentHighp.rangeMax}; mediump: ${info.fragmentMediump.precision} bits, range 2^±${info.fragmentMediump.rangeMax}`;
  drawPlot(api);
}

/** G over delta x P for the stable and the naive formula, side by side. */
function drawPlot(api: StabilityApi): void {
  const canvas = document.getElementById('stability-plot') as HTMLCanvasElement;
  const size = 256;
  // P on a log scale from 1e-2 to 1e2, so the NaN band of the naive form (P > 88.7) shows.
  const pAt = (y: number) => 10 ** (-2 + (4 * y) / (size - 1));
  const input: number[] = [];
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) input.push(x / (size - 1), pAt(y), 0, 0);
  const { data } = api.evaluate({ kernel: 'reflectanceScaling', inputs: [input] });
  const context = canvas.getContext('2d')!;
  const image = context.createImageData(2 * size, size);
  const counts = { stable: { nan: 0, inf: 0, outside: 0 }, naive: { nan: 0, inf: 0, outside: 0 } };
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const i = y * size + x;
      for (const [half, value] of [
        [0, data[4 * i]],
        [1, data[4 * i + 1]],
      ] as const) {
        const tally = half === 0 ? counts.stable : counts.naive;
        const o = 4 * ((size - 1 - y) * 2 * size + half * size + x);
        if (Number.isNaN(value) || !Number.isFinite(value)) {
          if (Number.isNaN(value)) tally.nan++;
          else tally.inf++;
          image.data.set([255, 0, 255, 255], o);
          continue;
        }
        if (value < 0 || value > 1) tally.outside++;
        const g = Math.round(255 * Math.min(1, Math.max(0, value)));
        const contour = [0.1, 0.5, 0.9].some((level) => Math.abs(value - level) < 0.006);
        image.data.set(contour ? [255, 200, 0, 255] : [g, g, g, 255], o);
      }
    }
  }
  context.putImageData(image, 0, 0);
  const table = document.getElementById('stability-summary') as HTMLTableElement;
  table.innerHTML = '';
  const header = table.insertRow();
  for (const text of ['on this grid (256 x 256, P 1e-2 .. 1e2)', 'NaN', 'Inf', 'outside [0, 1]']) header.insertCell().textContent = text;
  for (const [name, tally] of Object.entries(counts)) {
    const row = table.insertRow();
    row.insertCell().textContent = name === 'stable' ? 'reflectanceScaling (app)' : 'naive d / (exp(P)(1 - d) + d)';
    for (const value of [tally.nan, tally.inf, tally.outside]) row.insertCell().textContent = String(value);
  }
}

start();
