/**
 * Which #defines a mode compiles with: each variant includes only the code it needs
 * (no curvature or derivatives in plain styles, no smoothed normal unless sharpening,
 * no depth-gradient pass unless the hessian estimator is in use).
 */
import { modeInfo, modeNeeds, type ShadingStyle } from '../settings/modes.ts';
import type { CurvatureMethod, Settings } from '../settings/Settings.ts';

export interface ShaderVariant {
  /** Stable id for caching: the sorted define names. */
  key: string;
  defines: Record<string, string>;
  needsSmoothedNormal: boolean;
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
export type Measurement = 'color' | 'curvature' | 'position';

function variantOf(names: string[], extra: Omit<ShaderVariant, 'key' | 'defines'>): ShaderVariant {
  names.sort();
  return { key: names.join('|'), defines: Object.fromEntries(names.map((name) => [name, ''])), ...extra };
}

export function shaderVariant(settings: VariantSettings, measurement?: Measurement): ShaderVariant {
  const { style } = modeInfo(settings.mode);
  const needs = modeNeeds(settings.mode);
  const scalingHere = needs.reflectanceScaling && (settings.reflectanceScaling === 'all-styles' || style === 'blinn-phong');
  const curvature = style === 'curvature-view' || scalingHere || measurement === 'curvature';
  const methodDefine = curvature ? METHOD_DEFINES[settings.curvatureMethod] : null;
  const names = [STYLE_DEFINES[style]];
  if (needs.smoothedNormal) names.push('USE_SHARPENING');
  if (curvature) names.push('USE_CURVATURE');
  if (methodDefine) names.push(methodDefine);
  if (scalingHere) names.push('USE_REFLECTANCE_SCALING');
  if (measurement === 'color') names.push('MEASURE_COLOR');
  if (measurement === 'curvature') names.push('MEASURE_CURVATURE');
  if (measurement === 'position') names.push('MEASURE_POSITION');
  const hessian = methodDefine === 'CURVATURE_METHOD_HESSIAN';
  const depthGradientPass = hessian
    ? variantOf(needs.smoothedNormal ? ['PASS_DEPTH_GRADIENT', 'USE_SHARPENING'] : ['PASS_DEPTH_GRADIENT'], {
        needsSmoothedNormal: needs.smoothedNormal,
        needsVertexCurvature: false,
        depthGradientPass: null,
      })
    : null;
  return variantOf(names, {
    needsSmoothedNormal: needs.smoothedNormal,
    needsVertexCurvature: methodDefine === 'CURVATURE_METHOD_VERTEX',
    depthGradientPass,
  });
}
