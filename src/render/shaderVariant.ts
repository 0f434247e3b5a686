/**
 * Which #defines a mode compiles with: each variant includes only the code it needs
 * (no curvature or derivatives in plain styles, no smoothed normal unless sharpening).
 */
import { modeInfo, modeNeeds, type ShadingStyle } from '../settings/modes.ts';
import type { Settings } from '../settings/Settings.ts';

export interface ShaderVariant {
  /** Stable id for caching: the sorted define names. */
  key: string;
  defines: Record<string, string>;
  needsSmoothedNormal: boolean;
}

const STYLE_DEFINES: Record<ShadingStyle, string> = {
  lambert: 'STYLE_LAMBERT',
  'blinn-phong': 'STYLE_BLINN_PHONG',
  toon: 'STYLE_TOON',
  gooch: 'STYLE_GOOCH',
  'normal-view': 'STYLE_NORMAL_VIEW',
  'curvature-view': 'STYLE_CURVATURE_VIEW',
};

export type VariantSettings = Pick<Settings, 'mode' | 'curvatureMethod' | 'reflectanceScaling'>;

/** What a float read-back measures instead of the displayed colour. */
export type Measurement = 'color' | 'curvature' | 'position';

export function shaderVariant(settings: VariantSettings, measurement?: Measurement): ShaderVariant {
  const { style } = modeInfo(settings.mode);
  const needs = modeNeeds(settings.mode);
  const scalingHere = needs.reflectanceScaling && (settings.reflectanceScaling === 'all-styles' || style === 'blinn-phong');
  const curvature = style === 'curvature-view' || scalingHere || measurement === 'curvature';
  const names = [STYLE_DEFINES[style]];
  if (needs.smoothedNormal) names.push('USE_SHARPENING');
  if (curvature) names.push('USE_CURVATURE');
  if (curvature && settings.curvatureMethod === 'seed') names.push('CURVATURE_METHOD_SEED');
  if (scalingHere) names.push('USE_REFLECTANCE_SCALING');
  if (measurement === 'color') names.push('MEASURE_COLOR');
  if (measurement === 'curvature') names.push('MEASURE_CURVATURE');
  if (measurement === 'position') names.push('MEASURE_POSITION');
  names.sort();
  return {
    key: names.join('|'),
    defines: Object.fromEntries(names.map((name) => [name, ''])),
    needsSmoothedNormal: needs.smoothedNormal,
  };
}
