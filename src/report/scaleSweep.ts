/**
 * The scale section of issue 24: is the enhanced picture a property of the shape rather than
 * of its triangulation? At the default settings and camera, on colour read-backs:
 *   E       mean |L_enhanced - L_plain| (Rec. 709 luminance, covered pixels), the enhancement's strength
 *   D       mean |L_enhanced(T) - L_enhanced(reference)| against the finest tessellation; D_plain the same in Blinn-Phong
 *   two resolutions  a scan against its meshoptimizer simplification: D_enhanced / D_plain
 *   noise gain       mean |dL| between noisy and clean enhanced pictures / the same in Blinn-Phong
 */
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { Settings } from '../settings/Settings.ts';
import { DEFAULT_SETTINGS } from '../settings/presets.ts';
import { TEST_SURFACES, type TestSurfaceId } from '../models/curvatureTestSurfaces.ts';
import { displaceAlongNormals } from '../models/surfaceNoise.ts';
import { modelRadius } from '../geometry/meshMetrics.ts';
import { luminanceOf, pictureError, type ScalarImage } from './pictureQuality.ts';

export interface NoiseCase {
  surface: TestSurfaceId;
  tessellation: number;
  /** Displacement amplitude in per cent of the model radius. */
  amplitudePercent: number;
  seed: number;
  /** detailSigma values (per cent of the radius) measured beside the default. */
  detailSigmas: number[];
  /** Other settings measured beside the default (diagnostics: which term carries the noise). */
  variants?: Partial<Settings>[];
}

export interface ScaleConfig {
  name: string;
  width: number;
  height: number;
  surfaces: TestSurfaceId[];
  /** Ascending; the last is the reference picture. */
  tessellations: number[];
  /** Tessellations whose E is held to the band around the reference's. */
  bandTessellations: number[];
  /** The tessellation of the D target. */
  differenceTessellation: number;
  builtins: 'bumpy'[];
  /** A shared scan (shared-models/<file>) against its simplification to `simplifyRatio` of its triangles; null: none. */
  scan: string | null;
  simplifyRatio: number;
  /** Settings the scan pair is also measured with, beside the defaults (diagnostics, no target). */
  scanVariants: Partial<Settings>[];
  noise: NoiseCase[];
}

/** Which term carries the noise: the mask alone (no curvature scaling), the curvature scaling alone (no sharpening). */
const NOISE_TERMS: Partial<Settings>[] = [{ lambdaCurv: 0 }, { detailSigma: 1, lambdaCurv: 0 }, { lambdaSharp: 0 }];

export const SCALE_SWEEPS: Record<'tiny' | 'full', ScaleConfig> = {
  tiny: {
    name: 'tiny', width: 200, height: 150, surfaces: ['wave'], tessellations: [10_000, 40_000, 160_000], bandTessellations: [10_000, 40_000], differenceTessellation: 40_000,
    builtins: [], scan: null, simplifyRatio: 0.25, scanVariants: [], noise: [{ surface: 'wave', tessellation: 40_000, amplitudePercent: 0.1, seed: 1, detailSigmas: [0, 0.5] }],
  },
  full: {
    name: 'full', width: 400, height: 300, surfaces: ['sphere', 'capsule', 'torus', 'ellipsoid', 'saddle', 'wave'],
    tessellations: [10_000, 40_000, 160_000, 640_000], bandTessellations: [40_000, 160_000], differenceTessellation: 40_000,
    builtins: ['bumpy'], scan: 'stanford-bunny.obj', simplifyRatio: 0.25,
    scanVariants: [{ sigma: 2 * DEFAULT_SETTINGS.sigma }, { detailSigma: 0 }, { detailSigma: 1 }, { detailSigma: 3 }, { lambdaCurv: 0 }, { lambdaSharp: 0 }],
    noise: [
      ...(['sphere', 'capsule', 'torus', 'ellipsoid', 'saddle', 'wave'] as const).map((surface) => ({
        surface, tessellation: 160_000, amplitudePercent: 0.1, seed: 1, detailSigmas: surface === 'wave' ? [0, 0.1, 0.25, 0.5, 1, 2] : [0, 0.5, 1],
        variants: surface === 'wave' ? NOISE_TERMS : [],
      })),
      // per-vertex noise is finer on a finer mesh: the same wave at 40k and 640k
      ...[40_000, 640_000].map((tessellation) => ({
        surface: 'wave' as const, tessellation, amplitudePercent: 0.1, seed: 1, detailSigmas: [0, 0.5, 1], variants: tessellation === 640_000 ? NOISE_TERMS : [],
      })),
    ],
  },
};

/** Targets of issue 24, points 4 and 5. */

export interface PicturePair {
  plain: ScalarImage;
  enhanced: ScalarImage;
}

/** The mesh facts a row needs, from the app's modelInfo(). */
export interface MeshFacts {
  triangles: number;
  radius: number;
  meanEdgeLength: number;
  /** The default sigma in mean edge lengths of this mesh. */
  sigmaEdgeLengths: number;
}

export interface ScaleRow {
  model: string;
  tessellation: number | null;
  mesh: MeshFacts;
  /** mean |L_enhanced - L_plain| */
  e: number;
  /** Against the reference tessellation (null for the reference itself and for built-ins). */
  d: number | null;
  dPlain: number | null;
}

export interface NoiseRow {
  surface: TestSurfaceId;
  tessellation: number;
  amplitudePercent: number;
  /** Settings the row was measured with beyond the defaults. */
  variant: string;
  mesh: MeshFacts;
  eClean: number;
  noisyEnhanced: number;
  noisyPlain: number;
  gain: number;
}

export interface TwoResolutionRow {
  file: string;
  /** 'defaults', or the settings changed from them. */
  variant: string;
  triangles: [number, number];
  radius: [number, number];
  sigmaEdgeLengths: [number, number];
  e: [number, number];
  enhanced: number;
  plain: number;
  ratio: number;
}

export interface ScaleTarget {
  name: string;
  measured: string;
  limit: string;
  /** null: not measurable here, `note` says why. */
  pass: boolean | null;
  note: string;
}

export interface ScaleResult {
  config: ScaleConfig;
  sigma: number;
  detailSigma: number;
  rows: ScaleRow[];
  /** The scan against its simplification: the defaults first, then `scanVariants`. */
  twoResolutions: TwoResolutionRow[];
  noise: NoiseRow[];
  skipped: string[];
  targets: ScaleTarget[];
  seconds: number;
}

export interface ScaleHost {
  app: ShadingApp;
  resize(width: number, height: number): Promise<void>;
  /** The text of a shared scan, or the reason it cannot be had. */
  fetchScan?(file: string): Promise<{ text: string } | { problem: string }>;
  /** Parses an OBJ and simplifies it to `ratio` of its triangles (loaded on demand). */
  simplify?(text: string, ratio: number): Promise<{ positions: Float32Array; full: Uint32Array; simplified: Uint32Array }>;
  onProgress?(label: string): void;
}

const defaults = (): Partial<Settings> => ({ ...DEFAULT_SETTINGS, left: {} });
/** The defaults without changing the model: a loaded mesh stays shown while the settings keep naming the same built-in. */
const defaultsKeepingModel = (app: ShadingApp): Partial<Settings> => ({ ...defaults(), model: app.get().model, tessellation: app.get().tessellation });

/** The mean |dL| over pixels both pictures cover. */
export const meanAbsoluteDifference = (a: ScalarImage, b: ScalarImage): number => pictureError(a, b).mean;

/** Plain and enhanced Blinn-Phong pictures of what the app shows now, at the given size. */
export async function picturePair(app: ShadingApp, width: number, height: number): Promise<PicturePair> {
  const mode = app.get().mode;
  await app.set({ mode: 'blinn-phong' });
  const plain = luminanceOf(await app.measure('color', width, height));
  await app.set({ mode: 'enhanced-blinn-phong' });
  const enhanced = luminanceOf(await app.measure('color', width, height));
  await app.set({ mode });
  return { plain, enhanced };
}

/** E: the enhancement's strength. */
export const enhancementStrength = (pair: PicturePair): number => meanAbsoluteDifference(pair.enhanced, pair.plain);

const variantLabel = (patch: Partial<Settings>): string =>
  Object.entries(patch)
    .map(([key, value]) => `${key} ${typeof value === 'number' ? Number(value.toFixed(3)) : String(value)}`)
    .join(', ');

/** sigma (per cent of the model radius) in mean edge lengths of a mesh. */
export function sigmaInEdgeLengths(sigma: number, radius: number, meanEdgeLength: number): number {
  return (sigma * radius) / 100 / meanEdgeLength;
}

/** E and the mesh facts of the default settings patched by `patch` (the model's too). */
export async function measureStrength(app: ShadingApp, patch: Partial<Settings>, width: number, height: number): Promise<{ e: number; mesh: MeshFacts }> {
  await app.set({ ...defaults(), ...patch });
  return { e: enhancementStrength(await picturePair(app, width, height)), mesh: meshFacts(app) };
}

function meshFacts(app: ShadingApp): MeshFacts {
  const info = app.modelInfo();
  if (!info) throw new Error('scale sweep: no model shown');
  return {
    triangles: info.triangleCount,
    radius: info.radius,
    meanEdgeLength: info.meanEdgeLength,
    sigmaEdgeLengths: sigmaInEdgeLengths(app.get().sigma, info.radius, info.meanEdgeLength),
  };
}


export async function runScale(host: ScaleHost, config: ScaleConfig): Promise<ScaleResult> {
  const started = performance.now();
  const { app } = host;
  await host.resize(config.width, config.height);
  const { width, height } = config;
  const rows: ScaleRow[] = [];
  const skipped: string[] = [];
  for (const surface of config.surfaces) {
    const reference = config.tessellations[config.tessellations.length - 1];
    let referencePair: PicturePair | null = null;
    // the reference first, so every other tessellation is compared with it at once
    for (const tessellation of [reference, ...config.tessellations.slice(0, -1)]) {
      host.onProgress?.(`scale: ${surface} ${tessellation / 1000}k`);
      await app.set({ ...defaults(), model: surface, tessellation });
      const pair = await picturePair(app, width, height);
      referencePair ??= pair;
      const isReference = tessellation === reference;
      rows.push({
        model: surface, tessellation, mesh: meshFacts(app), e: enhancementStrength(pair),
        d: isReference ? null : meanAbsoluteDifference(pair.enhanced, referencePair.enhanced),
        dPlain: isReference ? null : meanAbsoluteDifference(pair.plain, referencePair.plain),
      });
    }
  }
  for (const model of config.builtins) {
    host.onProgress?.(`scale: ${model}`);
    await app.set({ ...defaults(), model });
    rows.push({ model, tessellation: null, mesh: meshFacts(app), e: enhancementStrength(await picturePair(app, width, height)), d: null, dPlain: null });
  }
  rows.sort((a, b) => (a.model === b.model ? (a.tessellation ?? 0) - (b.tessellation ?? 0) : 0));

  const twoResolutions: TwoResolutionRow[] = [];
  if (config.scan) {
    const scan = host.fetchScan && host.simplify ? await host.fetchScan(config.scan) : { problem: 'this page cannot fetch scans' };
    if ('problem' in scan) skipped.push(`${config.scan}: ${scan.problem}`);
    else {
      host.onProgress?.(`scale: ${config.scan} and its simplification`);
      const mesh = await host.simplify!(scan.text, config.simplifyRatio);
      const variants: [string, Partial<Settings>][] = [['defaults', {}], ...config.scanVariants.map((patch): [string, Partial<Settings>] => [variantLabel(patch), patch])];
      const measured: { pair: PicturePair; facts: MeshFacts }[][] = variants.map(() => []);
      for (const indices of [mesh.full, mesh.simplified]) {
        await app.set(defaultsKeepingModel(app));
        // loadTriangles hands its arrays to the Worker: copies, so the next load has them
        await app.loadTriangles(config.scan, mesh.positions.slice(), indices.slice());
        for (const [v, [, patch]] of variants.entries()) {
          await app.set({ ...defaultsKeepingModel(app), ...patch });
          measured[v].push({ pair: await picturePair(app, width, height), facts: meshFacts(app) });
        }
      }
      for (const [v, [variant]] of variants.entries()) {
        const [a, b] = measured[v];
        const enhanced = meanAbsoluteDifference(a.pair.enhanced, b.pair.enhanced);
        const plain = meanAbsoluteDifference(a.pair.plain, b.pair.plain);
        twoResolutions.push({
          file: config.scan, variant, triangles: [a.facts.triangles, b.facts.triangles], radius: [a.facts.radius, b.facts.radius],
          sigmaEdgeLengths: [a.facts.sigmaEdgeLengths, b.facts.sigmaEdgeLengths], e: [enhancementStrength(a.pair), enhancementStrength(b.pair)],
          enhanced, plain, ratio: enhanced / plain,
        });
      }
    }
  }

  const noise: NoiseRow[] = [];
  const detailSigma = DEFAULT_SETTINGS.detailSigma;
  for (const c of config.noise) {
    host.onProgress?.(`scale: noisy ${c.surface} ${c.tessellation / 1000}k`);
    // the default, and the other detail floors asked for
    const variants: [string, Partial<Settings>][] = [['defaults', {}]];
    for (const value of c.detailSigmas) if (value !== detailSigma) variants.push([variantLabel({ detailSigma: value }), { detailSigma: value }]);
    for (const patch of c.variants ?? []) variants.push([variantLabel(patch), patch]);
    noise.push(...(await measureNoise(app, c, variants, width, height)));
  }
  if (config.scan || config.noise.length) await app.showBuiltinModel();
  await app.set({ ...defaults() });
  const result: ScaleResult = {
    config, sigma: DEFAULT_SETTINGS.sigma, detailSigma, rows, twoResolutions, noise, skipped, targets: [], seconds: 0, // targets: scaleDocument.ts
  };
  result.seconds = (performance.now() - started) / 1000;
  return result;
}

/** Noise gain of one noisy surface at each of `variants` (label, settings beside the defaults). */
export async function measureNoise(app: ShadingApp, c: NoiseCase, variants: [string, Partial<Settings>][], width: number, height: number): Promise<NoiseRow[]> {
  const { positions: noisy, clean: positions, indices } = noisySurface(c);
  const pictures: Record<string, { clean?: PicturePair; noisy?: PicturePair; facts?: MeshFacts }> = {};
  for (const [label, shape] of [['clean', positions], ['noisy', noisy]] as const) {
    await app.set(defaultsKeepingModel(app));
    await app.loadTriangles(`${c.surface} ${c.tessellation / 1000}k ${label}`, shape.slice(), indices.slice());
    for (const [variant, patch] of variants) {
      await app.set({ ...defaultsKeepingModel(app), ...patch });
      const entry = (pictures[variant] ??= {});
      entry[label] = await picturePair(app, width, height);
      entry.facts ??= meshFacts(app);
    }
  }
  return variants.map(([variant]) => {
    const { clean: a, noisy: b, facts } = pictures[variant];
    const noisyEnhanced = meanAbsoluteDifference(b!.enhanced, a!.enhanced);
    const noisyPlain = meanAbsoluteDifference(b!.plain, a!.plain);
    return {
      surface: c.surface, tessellation: c.tessellation, amplitudePercent: c.amplitudePercent, variant, mesh: facts!,
      eClean: enhancementStrength(a!), noisyEnhanced, noisyPlain, gain: noisyEnhanced / noisyPlain,
    };
  });
}

/** A test surface with the noise of `c` (amplitude in per cent of the model radius, as the app measures it) and its clean positions. */
export function noisySurface(c: NoiseCase): { positions: Float32Array; clean: Float32Array; indices: Uint32Array } {
  const mesh = TEST_SURFACES[c.surface].build(c.tessellation);
  const amplitude = (c.amplitudePercent / 100) * modelRadius(mesh.positions);
  return { positions: displaceAlongNormals(mesh.positions, mesh.indices, amplitude, c.seed), clean: mesh.positions, indices: mesh.indices };
}
