import type { Settings } from './Settings.ts';

/**
 * What each side of a comparison may set for itself: every shading parameter. The model,
 * camera, light and background are shared, so that both sides show the same view.
 */
export const SIDE_PARAMETER_KEYS = [
  'sigma',
  'lambdaSharp',
  'lambdaCurv',
  'linkLambdas',
  'alpha',
  'curvatureMethod',
  'hessianForeshortening',
  'curvatureRange',
  'reflectanceScaling',
  'radianceEnhancement',
  'radianceInvert',
  'cavityRidge',
  'cavityValley',
  'ka',
  'kd',
  'ks',
  'shininess',
  'ambientColor',
  'diffuseColor',
  'specularColor',
  'toonQ',
  'toonR',
  'toonAmbientWeight',
  'toonDiffuseWeight',
  'toonBand1',
  'toonBand2',
  'toonBand3',
  'toonColor1',
  'toonColor2',
  'toonColor3',
  'toonColor4',
  'goochSurface',
  'goochWarm',
  'goochCool',
  'goochA',
  'goochB',
  'goochWarmOnLit',
] as const satisfies readonly (keyof Settings)[];
export type SideParameterKey = (typeof SIDE_PARAMETER_KEYS)[number];
export type SideOverrides = Partial<Pick<Settings, SideParameterKey>>;
