/**
 * Which #defines a mode compiles with: each variant includes only the code it needs
 * (no curvature or derivatives in plain styles, no smoothed normal unless sharpening,
 * no depth-gradient pass unless the hessian estimator is in use).
 */
import { MAX_EXAGGERATED_SCALES, modeNeeds, scalesReflectance, styleOf } from '../settings/modes.ts';
import type { CurvatureMethod, Settings } from '../settings/Settings.ts';
import type { TestSurfaceId } from '../models/curvatureTestSurfaces.ts';
import { styleDefine } from './styleChunks.ts';

export interface ShaderVariant {
  /** Stable id for caching: the sorted define names. */
  key: string;
  defines: Record<string, string>;
  needsSmoothedNormal: boolean;
  /** Reads the left side's own smoothed normals (attribute smoothNormalLeft) instead of smoothNormal. */
  readsLeftSmoothedNormal: boolean;
  /** Vertex estimators: per-vertex curvatures from the Worker. */
  needsVertexCurvature: boolean;
  /** Of those, K(n) itself (attribute vertexCurvature): where there is no n', and for the probe. */
  readsShadingCurvature: boolean;
  /**
   * The pair of per-vertex curvatures the vertex estimators read for n': K(n_b) and K(n_s)
   * ('smoothed'; n_b is n, or n_d of a detail floor) or K(n) and K(n'_v) ('sharpened',
   * vertex-exact). Null when not sharpening.
   */
  sharpeningCurvature: 'smoothed' | 'sharpened' | null;
  /** That curvature comes from the left side's attribute (sharpeningCurvatureLeft). */
  readsLeftSharpeningCurvature: boolean;
  /** The depth-gradient pass must run first (hessian estimator, peer methods); its variant. */
  depthGradientPass: ShaderVariant | null;
  /** Its picture depends on the pixel size (seed estimator, peer methods): no supersampled still frame. */
  pixelSized: boolean;
  /** Exaggerated shading: how many scales of normals it reads, from which side's attributes (scaleNormal0.. or scaleNormalLeft0..). */
  scaleNormals: { count: number; side: 'right' | 'left' } | null;
}

const METHOD_DEFINES: Record<CurvatureMethod, string[]> = {
  'shape-operator': [],
  hessian: ['CURVATURE_METHOD_HESSIAN'],
  vertex: ['CURVATURE_METHOD_VERTEX'],
  'vertex-exact': ['CURVATURE_METHOD_VERTEX', 'VERTEX_CURVATURE_EXACT'],
  seed: ['CURVATURE_METHOD_SEED'],
};

export type VariantSettings = Pick<Settings, 'mode' | 'curvatureMethod' | 'reflectanceScaling'> &
  Partial<Pick<Settings, 'exaggeratedScales' | 'alpha'>>;

/** P = (lambda_c |k|)^alpha without pow where alpha is 2 (the default) or 1 (reflectanceScaling.glsl). */
function curvatureMappingDefine(alpha: number | undefined): string[] {
  return alpha === 2 ? ['CURVATURE_MAPPING_SQUARE'] : alpha === 1 ? ['CURVATURE_MAPPING_LINEAR'] : [];
}

/** What a float read-back measures instead of the displayed colour. */
export type Measurement = 'color' | 'curvature' | 'position' | 'probe' | 'triangle';

/** A name may carry a value after a space ("EXAGGERATED_SCALES 5"). */
function variantOf(
  names: string[],
  extra: Omit<ShaderVariant, 'key' | 'defines' | 'scaleNormals'>,
  scaleNormals: ShaderVariant['scaleNormals'] = null,
): ShaderVariant {
  names.sort();
  const defines = Object.fromEntries(names.map((name) => [name.split(' ')[0], name.split(' ')[1] ?? '']));
  return { key: names.join('|'), defines, ...extra, scaleNormals };
}

export interface VariantOptions {
  /** The left side of a comparison has a sigma of its own, in a second attribute. */
  leftSmoothedNormal?: boolean;
  /** The variant draws the left side of a comparison (its vertex curvature of n' is its own). */
  leftSide?: boolean;
  /**
   * The `analytic` estimator, report only: the closed-form curvature of this test surface
   * replaces the selected method (it is no setting, so no other model can ask for it).
   */
  analyticSurface?: TestSurfaceId;
}

export function shaderVariant(settings: VariantSettings, measurement?: Measurement, options: VariantOptions = {}): ShaderVariant {
  // the style's folder declares its #define and what it reads (src/modes/<style>/mode.ts)
  const style = styleOf(settings.mode);
  const probe = measurement === 'probe';
  // the probe reports n_s, n', P and G whatever the mode shades with
  const needs = probe ? { smoothedNormal: true, curvature: true, reflectanceScaling: true } : modeNeeds(settings.mode);
  const scalingHere = probe || scalesReflectance(settings.mode, settings.reflectanceScaling);
  const curvature = style.showsCurvature === true || scalingHere || measurement === 'curvature';
  const analytic = curvature && options.analyticSurface !== undefined;
  const methodDefines = !curvature ? [] : analytic ? ['CURVATURE_METHOD_ANALYTIC'] : METHOD_DEFINES[settings.curvatureMethod];
  const names = [styleDefine(style.style)];
  if (analytic) names.push(`ANALYTIC_${options.analyticSurface!.toUpperCase()}`);
  const leftSmoothed = needs.smoothedNormal && options.leftSmoothedNormal === true;
  if (needs.smoothedNormal) names.push('USE_SHARPENING');
  if (leftSmoothed) names.push('SMOOTH_NORMAL_LEFT');
  if (curvature) names.push('USE_CURVATURE');
  names.push(...methodDefines);
  const vertexMethod = methodDefines.includes('CURVATURE_METHOD_VERTEX');
  const sharpeningCurvature =
    vertexMethod && needs.smoothedNormal ? (methodDefines.includes('VERTEX_CURVATURE_EXACT') ? 'sharpened' : 'smoothed') : null;
  const leftSharpening = sharpeningCurvature !== null && options.leftSide === true;
  if (leftSharpening) names.push('SHARPENING_CURVATURE_LEFT');
  if (scalingHere) names.push('USE_REFLECTANCE_SCALING', ...curvatureMappingDefine(settings.alpha));
  if (measurement === 'color') names.push('MEASURE_COLOR');
  if (measurement === 'curvature') names.push('MEASURE_CURVATURE');
  if (measurement === 'position') names.push('MEASURE_POSITION');
  if (probe) names.push('MEASURE_PROBE');
  if (probe || style.readsNormals) names.push('USE_ALL_NORMALS');
  const scaleNormals = style.scaleNormals
    ? { count: clampScales(settings.exaggeratedScales ?? 1), side: options.leftSide ? ('left' as const) : ('right' as const) }
    : null;
  if (scaleNormals) names.push(`EXAGGERATED_SCALES ${scaleNormals.count}`, ...(scaleNormals.side === 'left' ? ['EXAGGERATED_LEFT'] : []));
  const hessian = methodDefines.includes('CURVATURE_METHOD_HESSIAN');
  const peerBuffer = style.normalBuffer ?? null;
  const depthGradientPass =
    hessian || peerBuffer
      ? variantOf(
          [
            'PASS_DEPTH_GRADIENT',
            ...(peerBuffer ? [peerBuffer] : []),
            ...(needs.smoothedNormal ? ['USE_SHARPENING'] : []),
            ...(leftSmoothed ? ['SMOOTH_NORMAL_LEFT'] : []),
          ],
          {
            needsSmoothedNormal: needs.smoothedNormal,
            readsLeftSmoothedNormal: leftSmoothed,
            needsVertexCurvature: false,
            readsShadingCurvature: false,
            sharpeningCurvature: null,
            readsLeftSharpeningCurvature: false,
            depthGradientPass: null,
            pixelSized: false,
          },
        )
      : null;
  return variantOf(
    names,
    {
      needsSmoothedNormal: needs.smoothedNormal,
      readsLeftSmoothedNormal: leftSmoothed,
      needsVertexCurvature: vertexMethod,
      readsShadingCurvature: vertexMethod && (sharpeningCurvature === null || probe),
      sharpeningCurvature,
      readsLeftSharpeningCurvature: leftSharpening,
      depthGradientPass,
      pixelSized: methodDefines.includes('CURVATURE_METHOD_SEED') || peerBuffer !== null,
    },
    scaleNormals,
  );
}

function clampScales(count: number): number {
  return Math.min(MAX_EXAGGERATED_SCALES, Math.max(1, Math.round(count)));
}
