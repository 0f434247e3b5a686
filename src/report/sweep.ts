/**
 * The curvature sweep: surfaces x tessellations x render resolutions x estimators, each
 * measured for error against the closed form and for per-frame cost, plus the invariance
 * runs and the targets the report checks.
 */
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { CurvatureMethod } from '../settings/Settings.ts';
import { TEST_SURFACES, type TestSurfaceId } from '../models/curvatureTestSurfaces.ts';
import { curvatureError, DEFAULT_SILHOUETTE_BAND_PIXELS, type CurvatureErrorResult } from './curvatureError.ts';
import { timeFrames, type TimingMethod } from './frameTiming.ts';
import type { PictureQualityResult } from './pictureQualitySweep.ts';
import type { ScaleResult } from './scaleSweep.ts';

export interface SweepConfig {
  name: string;
  surfaces: TestSurfaceId[];
  tessellations: number[];
  resolutions: [number, number][];
  estimators: CurvatureMethod[];
  frames: number;
  bandPixels: number;
}

export const ESTIMATORS: CurvatureMethod[] = ['vertex', 'shape-operator', 'hessian', 'vertex-exact', 'seed'];

export const SWEEPS: Record<'tiny' | 'full', SweepConfig> = {
  tiny: {
    name: 'tiny',
    surfaces: ['sphere', 'saddle'],
    tessellations: [2_500],
    resolutions: [[200, 150]],
    estimators: ESTIMATORS,
    frames: 20,
    bandPixels: DEFAULT_SILHOUETTE_BAND_PIXELS,
  },
  full: {
    name: 'full',
    surfaces: ['sphere', 'capsule', 'torus', 'ellipsoid', 'saddle', 'wave'],
    tessellations: [2_500, 10_000, 40_000, 160_000],
    resolutions: [[400, 300], [800, 600]],
    estimators: ESTIMATORS,
    frames: 20,
    bandPixels: DEFAULT_SILHOUETTE_BAND_PIXELS,
  },
};

export interface SweepRow {
  surface: TestSurfaceId;
  tessellation: number;
  triangles: number;
  width: number;
  height: number;
  estimator: CurvatureMethod;
  frameMilliseconds: number;
  timing: TimingMethod;
  /** CPU cost of the vertex tensor (vertex estimator only). */
  precomputeMilliseconds: number | null;
  error: CurvatureErrorResult;
}

export interface InvarianceRun {
  label: string;
  medianEstimate: number;
  medianError: number;
  /** |median estimate / base median estimate - 1| */
  change: number;
}

export interface TargetCheck {
  name: string;
  measured: number;
  limit: number;
  pass: boolean;
}

export interface SweepResult {
  config: SweepConfig;
  renderer: string;
  userAgent: string;
  date: string;
  rows: SweepRow[];
  invariance: InvarianceRun[];
  targets: TargetCheck[];
  seconds: number;
  /** The picture-quality sweep (reportPage runs it after this one). */
  pictureQuality?: PictureQualityResult;
  scale?: ScaleResult;
}

/** The camera every run uses: oblique, so no surface is seen only face-on. */
export const SWEEP_VIEW = { cameraAzimuth: 30, cameraElevation: 25, cameraDistance: 3.6, modelScale: 1, mode: 'curvature' as const };

export interface SweepHost {
  app: ShadingApp;
  /** Sets the drawing size in CSS pixels (device pixel ratio 1) and waits until it applies. */
  resize(width: number, height: number): Promise<void>;
  onProgress?(done: number, total: number, label: string): void;
}

async function measureError(host: SweepHost, surfaceId: TestSurfaceId, bandPixels: number): Promise<CurvatureErrorResult> {
  const curvature = await host.app.measure('curvature');
  const position = await host.app.measure('position');
  const radius = host.app.modelInfo()!.radius;
  return curvatureError(curvature, position, TEST_SURFACES[surfaceId], radius, bandPixels);
}

export async function runSweep(host: SweepHost, config: SweepConfig): Promise<SweepResult> {
  const started = performance.now();
  const { app } = host;
  const gl = app.renderer.getContext() as WebGL2RenderingContext;
  const rows: SweepRow[] = [];
  const total = config.surfaces.length * config.tessellations.length * config.resolutions.length * config.estimators.length;
  let done = 0;
  for (const surface of config.surfaces) {
    for (const tessellation of config.tessellations) {
      await app.set({ ...SWEEP_VIEW, model: surface, tessellation });
      const triangles = app.modelInfo()!.triangleCount;
      for (const [width, height] of config.resolutions) {
        await host.resize(width, height);
        for (const estimator of config.estimators) {
          host.onProgress?.(done, total, `${surface} ${triangles} triangles ${width}x${height} ${estimator}`);
          await app.set({ curvatureMethod: estimator });
          const timing = await timeFrames(gl, () => app.drawNow(), config.frames);
          rows.push({
            surface,
            tessellation,
            triangles,
            width,
            height,
            estimator,
            frameMilliseconds: timing.medianMilliseconds,
            timing: timing.method,
            precomputeMilliseconds: estimator === 'vertex' ? app.vertexCurvatureCost() : null,
            error: await measureError(host, surface, config.bandPixels),
          });
          done++;
        }
      }
    }
  }
  const invariance = await runInvariance(host, config);
  const result: SweepResult = {
    config,
    renderer: rendererString(gl),
    userAgent: navigator.userAgent,
    date: new Date().toISOString(),
    rows,
    invariance,
    targets: [],
    seconds: (performance.now() - started) / 1000,
  };
  result.targets = await checkTargets(host, result);
  host.onProgress?.(total, total, 'done');
  return result;
}

/** shape-operator on the sphere: as framed, zoomed 2x, and scaled by 1e6. */
async function runInvariance(host: SweepHost, config: SweepConfig): Promise<InvarianceRun[]> {
  const { app } = host;
  const [width, height] = config.resolutions[config.resolutions.length - 1];
  await host.resize(width, height);
  const tessellation = config.tessellations[config.tessellations.length - 1];
  const cases = [
    { label: 'as framed', patch: {} },
    { label: 'zoomed 2x', patch: { cameraDistance: SWEEP_VIEW.cameraDistance / 2 } },
    { label: 'model scaled by 1e6', patch: { modelScale: 1e6 } },
    { label: 'model scaled by 1e-6', patch: { modelScale: 1e-6 } },
  ];
  const runs: InvarianceRun[] = [];
  for (const { label, patch } of cases) {
    await app.set({ ...SWEEP_VIEW, model: 'sphere', tessellation, curvatureMethod: 'shape-operator', ...patch });
    const error = await measureError(host, 'sphere', config.bandPixels);
    const base = runs[0]?.medianEstimate ?? error.medianEstimate;
    runs.push({ label, medianEstimate: error.medianEstimate, medianError: error.awayFromSilhouette.median, change: Math.abs(error.medianEstimate / base - 1) });
  }
  await app.set({ ...SWEEP_VIEW });
  return runs;
}

/** The targets, measured on the cases they name (run here if the sweep lacks them). */
async function checkTargets(host: SweepHost, result: SweepResult): Promise<TargetCheck[]> {
  const find = async (surface: TestSurfaceId, estimator: CurvatureMethod): Promise<CurvatureErrorResult> => {
    const row = result.rows.find((r) => r.surface === surface && r.estimator === estimator && r.tessellation === 40_000 && r.width === 800 && r.height === 600);
    if (row) return row.error;
    await host.resize(800, 600);
    await host.app.set({ ...SWEEP_VIEW, model: surface, tessellation: 40_000, curvatureMethod: estimator });
    return measureError(host, surface, result.config.bandPixels);
  };
  const sphere = await find('sphere', 'shape-operator');
  const torus = await find('torus', 'shape-operator');
  const hessian = await find('sphere', 'hessian');
  const vertex = await find('sphere', 'vertex');
  const check = (name: string, measured: number, limit: number): TargetCheck => ({ name, measured, limit, pass: measured <= limit });
  const maxChange = Math.max(...result.invariance.slice(1, 3).map((run) => run.change));
  return [
    check('shape-operator, sphere 40k, 800x600, away from silhouette: median', sphere.awayFromSilhouette.median, 0.02),
    check('shape-operator, sphere 40k, 800x600, away from silhouette: 95th percentile', sphere.awayFromSilhouette.p95, 0.1),
    check('shape-operator, torus 40k, 800x600, away from silhouette: median', torus.awayFromSilhouette.median, 0.05),
    check('invariance: zoom 2x or scale 1e6 changes the median estimate by', maxChange, 0.03),
    check('hessian, sphere 40k, 800x600, away from silhouette: median', hessian.awayFromSilhouette.median, 0.1),
    check('vertex, sphere 40k, 800x600, away from silhouette: median', vertex.awayFromSilhouette.median, 0.1),
  ];
}

function rendererString(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
}
