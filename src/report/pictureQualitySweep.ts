/**
 * The picture-quality sweep of issue 11: on coarse analytic surfaces, the built-in models
 * and the shared scans, in enhanced Blinn-Phong with the default settings and camera, every
 * estimator's quad blockiness, facet contrast, roughness and frame time; on the analytic
 * surfaces the picture error against the `analytic` estimator's picture (lambdaSharp = 0);
 * and the crawl index while orbiting. Targets from the points 2 and 5. On the same
 * models, the shape-depiction methods compared (issue 13) by the same metrics of their
 * luminance, since the peers have no curvature image of the paper's kind.
 */
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { ModeId } from '../settings/modes.ts';
import { COMPARED_METHODS } from '../settings/comparedModes.ts';
import { CURVATURE_METHODS, type CurvatureMethod, type Settings } from '../settings/Settings.ts';
import { DEFAULT_SETTINGS } from '../settings/presets.ts';
import type { TestSurfaceId } from '../models/curvatureTestSurfaces.ts';
import { timeFrames, type TimingMethod } from './frameTiming.ts';
import {
  channelOf, crawlIndex, facetContrast, luminanceOf, pictureError, quadBlockiness, roughness,
  type CrawlIndex, type HardEdges, type PictureError, type ScalarImage, type TriangleImage,
} from './pictureQuality.ts';

export interface PictureQualityConfig {
  name: string;
  width: number;
  height: number;
  surfaces: TestSurfaceId[];
  tessellations: number[];
  builtins: ('bumpy' | 'bunny')[];
  /** OBJ files the page fetches from shared-models/ (npm run report serves $MODELS_DIR there). */
  scans: string[];
  estimators: CurvatureMethod[];
  /** The methods compared by their luminance, each in its default settings. */
  methods: ModeId[];
  timingFrames: number;
  crawlModels: ('bumpy' | 'bunny')[];
  crawlFrames: number;
  crawlStepDegrees: number;
}

export const SHARED_SCANS = ['stanford-bunny.obj', 'armadillo.obj', 'dragon.obj', 'fandisk.obj'];

export const PICTURE_QUALITY_SWEEPS: Record<'tiny' | 'full', PictureQualityConfig> = {
  tiny: {
    name: 'tiny', width: 200, height: 150, surfaces: ['sphere'], tessellations: [2_500], builtins: ['bumpy'], scans: [],
    estimators: [...CURVATURE_METHODS], methods: [...COMPARED_METHODS], timingFrames: 3, crawlModels: ['bumpy'], crawlFrames: 3, crawlStepDegrees: 0.5,
  },
  full: {
    name: 'full', width: 800, height: 600, surfaces: ['sphere', 'capsule', 'torus', 'ellipsoid', 'saddle', 'wave'], tessellations: [2_500, 10_000],
    builtins: ['bumpy', 'bunny'], scans: SHARED_SCANS, estimators: [...CURVATURE_METHODS], methods: [...COMPARED_METHODS], timingFrames: 10, crawlModels: ['bumpy', 'bunny'], crawlFrames: 30, crawlStepDegrees: 0.5,
  },
};

/**
 * Neighbours further apart in depth than this many pixel footprints are across an occlusion,
 * not a mesh edge: a surface has to be seen at more than atan(3) = 72 degrees from face-on
 * before its own neighbours differ that much. At 10 footprints the dragon's thin parts, in
 * front of one another within that depth, counted as edges (facet contrast 1.32; 0.98 at 3,
 * 0.92 at 1, 0.92 at 0.5; the armadillo 0.91, 0.90, 0.90, 0.91).
 */
export const OCCLUSION_JUMP_PIXELS = 3;

export type PictureEstimator = CurvatureMethod | 'analytic';

export interface PictureQualityRow {
  /** 'sphere 2.5k', 'bumpy', 'armadillo.obj' */
  model: string;
  source: 'analytic' | 'builtin' | 'scan';
  triangles: number;
  estimator: PictureEstimator;
  blockiness: number;
  facetContrast: number;
  roughness: number;
  /** Analytic surfaces only: enhanced Blinn-Phong luminance against the analytic picture, lambdaSharp = 0. */
  pictureError: PictureError | null;
  /** NaN for the analytic reference, which the app does not draw on screen. */
  frameMilliseconds: number;
  timing: TimingMethod | null;
}

/** A shape-depiction method on one model: the picture metrics of its luminance. */
export interface MethodRow {
  model: string;
  source: PictureQualityRow['source'];
  triangles: number;
  mode: ModeId;
  /** Quad blockiness, facet contrast and roughness of the luminance image. */
  blockiness: number;
  facetContrast: number;
  roughness: number;
  frameMilliseconds: number;
  timing: TimingMethod | null;
}

export interface CrawlRow {
  model: string;
  mode: 'blinn-phong' | 'enhanced-blinn-phong';
  estimator: CurvatureMethod;
  crawl: CrawlIndex;
}

export interface PictureTarget {
  name: string;
  measured: number;
  limit: number;
  /** null: not measurable at this sweep's size; `note` says why. */
  pass: boolean | null;
  note?: string;
}

export interface PictureQualityResult {
  config: PictureQualityConfig;
  defaultEstimator: CurvatureMethod;
  /** The roughness reference, when the app has it. */
  referenceEstimator: CurvatureMethod | null;
  rows: PictureQualityRow[];
  methodRows: MethodRow[];
  crawl: CrawlRow[];
  /** Models not measured, each with the reason. */
  skipped: string[];
  /** Targets that could not be checked, each with the reason. */
  unchecked: string[];
  targets: PictureTarget[];
  seconds: number;
}

export interface PictureQualityHost {
  app: ShadingApp;
  resize(width: number, height: number): Promise<void>;
  /** Shows a shared scan; resolves to null when shown, else the reason it is skipped. */
  loadScan(file: string): Promise<string | null>;
  onProgress?(label: string): void;
}

const REFERENCE_ESTIMATOR = 'vertex-exact';

const defaults = (): Partial<Settings> => ({ ...DEFAULT_SETTINGS, left: {} });

function triangleImage(image: { width: number; height: number; data: Float32Array }): TriangleImage {
  const ids = channelOf(image, 0);
  return { width: image.width, height: image.height, triangle: ids.values, depth: channelOf(image, 1).values, covered: ids.covered };
}

/** Curvature image of what the app shows now (or the closed form), with the three metrics. */
async function curvatureMetrics(app: ShadingApp, triangles: TriangleImage, maxDepthStepPerDepth: number, analytic: boolean, hardEdges?: HardEdges) {
  const curvature: ScalarImage = channelOf(await app.measure('curvature', undefined, undefined, { analyticCurvature: analytic }), 0);
  return { blockiness: quadBlockiness(curvature, hardEdges), facetContrast: facetContrast(curvature, triangles, maxDepthStepPerDepth, hardEdges), roughness: roughness(curvature) };
}

/**
 * Where the mesh was split at hard edges (creases), the curvature jumps there on purpose:
 * pixels whose shading normals n turn by more than the crease angle are left out of the
 * blockiness and facet contrast. Null for meshes without creases.
 */
async function hardEdgesOf(app: ShadingApp): Promise<HardEdges | undefined> {
  const info = app.modelInfo();
  if (!info || info.creaseEdgeCount === 0) return undefined;
  const mode = app.get().mode;
  await app.set({ mode: 'normal' });
  const { data } = await app.measure('color');
  await app.set({ mode });
  const normals = new Float32Array((data.length / 4) * 3);
  for (let i = 0, j = 0; i < data.length; i += 4, j += 3) {
    normals[j] = 2 * data[i] - 1;
    normals[j + 1] = 2 * data[i + 1] - 1;
    normals[j + 2] = 2 * data[i + 2] - 1;
  }
  return { normals, minCosine: Math.cos((info.creaseAngle * Math.PI) / 360) }; // half the crease angle
}

interface ModelRows {
  rows: PictureQualityRow[];
  methodRows: MethodRow[];
}

async function measureModel(host: PictureQualityHost, config: PictureQualityConfig, model: string, source: PictureQualityRow['source']): Promise<ModelRows> {
  const { app } = host;
  const gl = app.renderer.getContext() as WebGL2RenderingContext;
  const triangles = triangleImage(await app.measure('triangle'));
  const hardEdges = await hardEdgesOf(app);
  const footprintPerDepth = (2 * Math.tan((app.camera.fov * Math.PI) / 360)) / config.height;
  const maxStep = OCCLUSION_JUMP_PIXELS * footprintPerDepth;
  const triangleCount = app.modelInfo()?.triangleCount ?? 0;
  const analytic = source === 'analytic';
  const lambdaSharp = app.get().lambdaSharp;
  let reference: ScalarImage | null = null;
  if (analytic) {
    await app.set({ lambdaSharp: 0 });
    reference = luminanceOf(await app.measure('color', undefined, undefined, { analyticCurvature: true }));
    await app.set({ lambdaSharp });
  }
  const rows: PictureQualityRow[] = [];
  for (const estimator of config.estimators) {
    host.onProgress?.(`${model}: ${estimator}`);
    await app.set({ curvatureMethod: estimator });
    const timing = await timeFrames(gl, () => app.drawNow(), config.timingFrames);
    const metrics = await curvatureMetrics(app, triangles, maxStep, false, hardEdges);
    let error: PictureError | null = null;
    if (reference) {
      await app.set({ lambdaSharp: 0 });
      error = pictureError(luminanceOf(await app.measure('color')), reference);
      await app.set({ lambdaSharp });
    }
    rows.push({ model, source, triangles: triangleCount, estimator, ...metrics, pictureError: error, frameMilliseconds: timing.medianMilliseconds, timing: timing.method });
  }
  if (analytic) {
    await app.set({ curvatureMethod: DEFAULT_SETTINGS.curvatureMethod });
    const metrics = await curvatureMetrics(app, triangles, maxStep, true, hardEdges);
    rows.push({ model, source, triangles: triangleCount, estimator: 'analytic', ...metrics, pictureError: null, frameMilliseconds: NaN, timing: null });
  }
  const methodRows: MethodRow[] = [];
  const shownMode = app.get().mode;
  await app.set({ curvatureMethod: DEFAULT_SETTINGS.curvatureMethod });
  for (const mode of config.methods) {
    host.onProgress?.(`${model}: ${mode}`);
    await app.set({ mode });
    const timing = await timeFrames(gl, () => app.drawNow(), config.timingFrames);
    const luminance = luminanceOf(await app.measure('color'));
    methodRows.push({
      model, source, triangles: triangleCount, mode,
      blockiness: quadBlockiness(luminance, hardEdges), facetContrast: facetContrast(luminance, triangles, maxStep, hardEdges), roughness: roughness(luminance),
      frameMilliseconds: timing.medianMilliseconds, timing: timing.method,
    });
  }
  await app.set({ mode: shownMode });
  return { rows, methodRows };
}

async function measureCrawl(host: PictureQualityHost, config: PictureQualityConfig, model: 'bumpy' | 'bunny', mode: CrawlRow['mode']): Promise<CrawlRow> {
  const { app } = host;
  host.onProgress?.(`crawl: ${model}, ${mode}`);
  await app.set({ ...defaults(), model, mode });
  const start = app.get().cameraAzimuth;
  const frames: ScalarImage[] = [];
  for (let t = 0; t < config.crawlFrames; t++) {
    await app.set({ cameraAzimuth: start + t * config.crawlStepDegrees });
    frames.push(luminanceOf(await app.measure('color')));
  }
  return { model, mode, estimator: app.get().curvatureMethod, crawl: crawlIndex(frames) };
}

export async function runPictureQuality(host: PictureQualityHost, config: PictureQualityConfig): Promise<PictureQualityResult> {
  const started = performance.now();
  const { app } = host;
  await host.resize(config.width, config.height);
  const rows: PictureQualityRow[] = [];
  const methodRows: MethodRow[] = [];
  const skipped: string[] = [];
  const add = (measured: ModelRows) => {
    rows.push(...measured.rows);
    methodRows.push(...measured.methodRows);
  };
  for (const surface of config.surfaces) {
    for (const tessellation of config.tessellations) {
      await app.set({ ...defaults(), model: surface, tessellation });
      add(await measureModel(host, config, `${surface} ${tessellation / 1000}k`, 'analytic'));
    }
  }
  for (const model of config.builtins) {
    await app.set({ ...defaults(), model });
    add(await measureModel(host, config, model, 'builtin'));
  }
  let scanShown = false;
  for (const file of config.scans) {
    host.onProgress?.(`loading ${file}`);
    await app.set({ ...defaults(), model: app.get().model });
    const problem = await host.loadScan(file);
    if (problem) {
      skipped.push(`${file}: ${problem}`);
      continue;
    }
    scanShown = true;
    add(await measureModel(host, config, file, 'scan'));
  }
  // a loaded file stays shown while the settings name a built-in model: show the built-in again
  if (scanShown) await app.showBuiltinModel();
  const crawl: CrawlRow[] = [];
  for (const model of config.crawlModels) {
    for (const mode of ['blinn-phong', 'enhanced-blinn-phong'] as const) crawl.push(await measureCrawl(host, config, model, mode));
  }
  await app.set({ ...defaults() });
  const result: PictureQualityResult = {
    config,
    defaultEstimator: DEFAULT_SETTINGS.curvatureMethod,
    referenceEstimator: (CURVATURE_METHODS as readonly string[]).includes(REFERENCE_ESTIMATOR) ? (REFERENCE_ESTIMATOR as CurvatureMethod) : null,
    rows,
    methodRows,
    crawl,
    skipped,
    unchecked: [],
    targets: [],
    seconds: 0,
  };
  checkPictureTargets(result);
  result.seconds = (performance.now() - started) / 1000;
  return result;
}

/** Issue 11, point 2 (every model, the default estimator) and point 5 (crawl, enhanced against plain). */
export function checkPictureTargets(result: PictureQualityResult): void {
  const check = (name: string, measured: number, limit: number): PictureTarget => ({ name, measured, limit, pass: measured <= limit });
  const { width, height } = result.config;
  // NaN: no pair of pixels qualified (facet contrast needs two pixels of one triangle on each side of an edge)
  const facet = (name: string, measured: number): PictureTarget =>
    Number.isNaN(measured)
      ? { name, measured, limit: 1.15, pass: null, note: `n/a: no triangle edge with 2 pixels of each triangle beside it at ${width}x${height} (the triangles are smaller than that on screen)` }
      : check(name, measured, 1.15);
  const models = [...new Set(result.rows.map((r) => r.model))];
  for (const model of models) {
    const row = (estimator: PictureEstimator) => result.rows.find((r) => r.model === model && r.estimator === estimator);
    const chosen = row(result.defaultEstimator);
    if (!chosen) continue;
    result.targets.push(check(`${model}, ${result.defaultEstimator} (default): quad blockiness`, chosen.blockiness, 1.05));
    result.targets.push(facet(`${model}, ${result.defaultEstimator} (default): facet contrast`, chosen.facetContrast));
    const reference = result.referenceEstimator ? row(result.referenceEstimator) : undefined;
    if (reference) result.targets.push(check(`${model}, ${result.defaultEstimator} (default): roughness / ${result.referenceEstimator}'s`, chosen.roughness / reference.roughness, 1.2));
  }
  if (!result.referenceEstimator) result.unchecked.push(`roughness against the reference: this build has no "${REFERENCE_ESTIMATOR}" estimator (curvature methods: ${CURVATURE_METHODS.join(', ')})`);
  for (const model of [...new Set(result.crawl.map((c) => c.model))]) {
    const plain = result.crawl.find((c) => c.model === model && c.mode === 'blinn-phong');
    const enhanced = result.crawl.find((c) => c.model === model && c.mode === 'enhanced-blinn-phong');
    if (plain && enhanced) result.targets.push(check(`${model}: crawl index, enhanced / plain Blinn-Phong (${enhanced.estimator})`, enhanced.crawl.index / plain.crawl.index, 1.15));
  }
}
