/**
 * Which #defines a mode compiles with: each variant includes only the code it needs
 * (no curvature or derivatives in plain styles, no smoothed normal unless sharpening,
 * no depth-gradient pass unless the hessian estimator is in use).
 */
import { modeInfo, modeNeeds, scalesReflectance, type ShadingStyle } from '../settings/modes.ts';
import type { CurvatureMethod, Settings } from '../settings/Settings.ts';
import type { TestSurfaceId } from '../geometry/curvatureTestSurfaces.ts';

export interface ShaderVariant {
  /** Stable id for caching: the sorted define names. */
  key: string;
  defines: Record<string, string>;
  needsSmoothedNormal: boolean;
  /** Reads the left side's own smoothed normals (attribute smoothNormalLeft) instead of smoothNormal. */
  readsLeftSmoothedNormal: boolean;
  /** The per-vertex curvature attribute (vertex estimator). */
  needsVertexCurvature: boolean;
  /** The depth-gradient pass must run first (hessian estimator); its variant. */
  depthGradientPass: ShaderVariant | null;
}

const STYLE_DEFINES: Record<ShadingStyle, string> = {
  lambert: 'STYLE_LAMBERT',
  'blinn-phong': 'STYLE_BLINN_PHONG',
  toon: 'STYLE_TOON',
  gooch: 'STYLE_GOOCH',
  'normal-view': 'STYLE_NORMAL_VIEW',
  'curvature-view': 'STYLE_CURVATURE_VIEW',
};

const METHOD_DEFINES: Record<CurvatureMethod, string | null> = {
  'shape-operator': null,
  hessian: 'CURVATURE_METHOD_HESSIAN',
  vertex: 'CURVATURE_METHOD_VERTEX',
  seed: 'CURVATURE_METHOD_SEED',
};

export type VariantSettings = Pick<Settings, 'mode' | 'curvatureMethod' | 'reflectanceScaling'>;

/** What a float read-back measures instead of the displayed colour. */
export type Measurement = 'color' | 'curvature' | 'position' | 'probe' | 'triangle';

function variantOf(names: string[], extra: Omit<ShaderVariant, 'key' | 'defines'>): ShaderVariant {
  names.sort();
  return { key: names.join('|'), defines: Object.fromEntries(names.map((name) => [name, ''])), ...extra };
}

export interface VariantOptions {
  /** The left side of a comparison has a sigma of its own, in a second attribute. */
  leftSmoothedNormal?: boolean;
  /**
   * The `analytic` estimator, report only: the closed-form curvature of this test surface
   * replaces the selected method (it is no setting, so no other model can ask for it).
   */
  analyticSurface?: TestSurfaceId;
}

export function shaderVariant(settings: VariantSettings, measurement?: Measurement, options: VariantOptions = {}): ShaderVariant {
  const { style } = modeInfo(settings.mode);
  const probe = measurement === 'probe';
  // the probe reports n_s, n', P and G whatever the mode shades with
  const needs = probe ? { smoothedNormal: true, curvature: true, reflectanceScaling: true } : modeNeeds(settings.mode);
  const scalingHere = probe || scalesReflectance(settings.mode, settings.reflectanceScaling);
  const curvature = style === 'curvature-view' || scalingHere || measurement === 'curvature';
  const analytic = curvature && options.analyticSurface !== undefined;
  const methodDefine = !curvature ? null : analytic ? 'CURVATURE_METHOD_ANALYTIC' : METHOD_DEFINES[settings.curvatureMethod];
  const names = [STYLE_DEFINES[style]];
  if (analytic) names.push(`ANALYTIC_${options.analyticSurface!.toUpperCase()}`);
  const leftSmoothed = needs.smoothedNormal && options.leftSmoothedNormal === true;
  if (needs.smoothedNormal) names.push('USE_SHARPENING');
  if (leftSmoothed) names.push('SMOOTH_NORMAL_LEFT');
  if (curvature) names.push('USE_CURVATURE');
  if (methodDefine) names.push(methodDefine);
  if (scalingHere) names.push('USE_REFLECTANCE_SCALING');
  if (measurement === 'color') names.push('MEASURE_COLOR');
  if (measurement === 'curvature') names.push('MEASURE_CURVATURE');
  if (measurement === 'position') names.push('MEASURE_POSITION');
  if (probe) names.push('MEASURE_PROBE');
  const hessian = methodDefine === 'CURVATURE_METHOD_HESSIAN';
  const depthGradientPass = hessian
    ? variantOf(['PASS_DEPTH_GRADIENT', ...(needs.smoothedNormal ? ['USE_SHARPENING'] : []), ...(leftSmoothed ? ['SMOOTH_NORMAL_LEFT'] : [])], {
        needsSmoothedNormal: needs.smoothedNormal,
        readsLeftSmoothedNormal: leftSmoothed,
        needsVertexCurvature: false,
        depthGradientPass: null,
      })
    : null;
  return variantOf(names, {
    needsSmoothedNormal: needs.smoothedNormal,
    readsLeftSmoothedNormal: leftSmoothed,
    needsVertexCurvature: methodDefine === 'CURVATURE_METHOD_VERTEX',
    depthGradientPass,
  });
}
