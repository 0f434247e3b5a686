/**
 * The one typed settings object. The GUI, the URL and the automation API all read and
 * write it through SETTINGS_SCHEMA, which gives every parameter its type, range and label;
 * SETTINGS_HELP (settingsHelp.ts) gives its meaning in the method's terms.
 */
import { MODE_IDS, type ModeId } from './modes.ts';
import { TEST_SURFACE_IDS } from '../models/curvatureTestSurfaces.ts';
import { CREASE_MODES, type CreaseMode } from '../geometry/creaseChoice.ts';
import { color, num, type ParamSpec } from './parameterSpec.ts';
import { EXAGGERATED_SHADING_SCHEMA } from './exaggeratedShadingSettings.ts';
import type { SideOverrides } from './sideParameters.ts';

export type { ParamSpec } from './parameterSpec.ts';

export const MODEL_IDS = ['bumpy', 'bunny', ...TEST_SURFACE_IDS] as const;
export type ModelId = (typeof MODEL_IDS)[number];

/** The built-in lessons (src/lessons/builtin/); their texts load only when one is opened. */
export const BUILTIN_LESSON_IDS = ['method', 'curvature', 'methods'] as const;
/** The most steps a lesson may have. */
export const MAX_LESSON_STEPS = 100;

export const CURVATURE_METHODS = ['vertex', 'shape-operator', 'hessian', 'vertex-exact', 'seed'] as const;
export type CurvatureMethod = (typeof CURVATURE_METHODS)[number];

export const REFLECTANCE_SCALING_SCOPES = ['all-styles', 'blinn-phong-only'] as const;
export const COMPARE_LAYOUTS = ['off', 'split', 'side-by-side', 'difference'] as const;
export type CompareLayout = (typeof COMPARE_LAYOUTS)[number];
export const COMPARE_LEFT_MODES = ['auto', ...MODE_IDS] as const;
export type CompareLeftMode = (typeof COMPARE_LEFT_MODES)[number];

export type ReflectanceScalingScope = (typeof REFLECTANCE_SCALING_SCOPES)[number];

/** The model's axis that points up on screen; "y" is +Y (glTF's convention), "-z" is -Z. */
export const UP_AXES = ['y', '-y', 'z', '-z', 'x', '-x'] as const;
export type UpAxis = (typeof UP_AXES)[number];

/** A colour as '#rrggbb', used as display values (no colour management, like the seed). */
export type HexColor = string;

export interface Settings {
  mode: ModeId;
  model: ModelId;
  tessellation: number;
  modelScale: number;
  upAxis: UpAxis;
  creases: CreaseMode;
  creaseAngle: number;

  compare: CompareLayout;
  compareLeftMode: CompareLeftMode;
  /** The left side's own shading parameters; a key absent here follows the right side. */
  left: SideOverrides;
  splitPosition: number;
  differenceGain: number;

  sigma: number;
  detailSigma: number;
  lambdaSharp: number;
  lambdaCurv: number;
  linkLambdas: boolean;
  alpha: number;
  curvatureMethod: CurvatureMethod;
  hessianForeshortening: number;
  curvatureRange: number;
  reflectanceScaling: ReflectanceScalingScope;

  radianceEnhancement: number;
  radianceInvert: boolean;
  radianceLitSpheres: boolean;
  radianceTransition: number;
  cavityRidge: number;
  cavityValley: number;
  exaggeratedScales: number;
  exaggeratedSigma0: number;
  exaggeratedContribution: number;
  exaggeration: number;

  ka: number;
  kd: number;
  ks: number;
  shininess: number;
  ambientColor: HexColor;
  diffuseColor: HexColor;
  specularColor: HexColor;

  toonQ: number;
  toonR: number;
  toonAmbientWeight: number;
  toonDiffuseWeight: number;
  toonBand1: number;
  toonBand2: number;
  toonBand3: number;
  toonColor1: HexColor;
  toonColor2: HexColor;
  toonColor3: HexColor;
  toonColor4: HexColor;

  goochSurface: HexColor;
  goochWarm: HexColor;
  goochCool: HexColor;
  goochA: number;
  goochB: number;
  goochWarmOnLit: boolean;

  lightAzimuth: number;
  lightElevation: number;
  lightFollowsCamera: boolean;
  cameraAzimuth: number;
  cameraElevation: number;
  cameraDistance: number;
  background: HexColor;

  /** '' (none), a built-in lesson's id, or the address of a lesson file (docs/lessons.md). */
  lesson: string;
  /** The lesson's step, from 1. */
  lessonStep: number;
}

export { SIDE_PARAMETER_KEYS, type SideParameterKey, type SideOverrides } from './sideParameters.ts';

/** The settings that are single parameters (everything but the left side's overrides). */
export type ParameterKey = Exclude<keyof Settings, 'left'>;

export const SETTINGS_SCHEMA: { readonly [K in ParameterKey]: ParamSpec } = {
  mode: {
    kind: 'enum',
    folder: 'Model',
    label: 'mode',
    options: MODE_IDS,
  },
  model: {
    kind: 'enum',
    folder: 'Model',
    label: 'model',
    options: MODEL_IDS,
  },
  tessellation: num('Model', 'tessellation (triangles)', 200, 1_000_000, 100),
  creases: {
    kind: 'enum',
    folder: 'Model',
    label: 'hard edges',
    options: CREASE_MODES,
  },
  creaseAngle: num('Model', 'crease angle (degrees)', 1, 179, 1),
  modelScale: num('Model', 'model scale', 1e-6, 1e6, 0.001),
  upAxis: {
    kind: 'enum',
    folder: 'Model',
    label: 'up axis',
    options: UP_AXES,
  },

  compare: {
    kind: 'enum',
    folder: 'Compare',
    label: 'compare',
    options: COMPARE_LAYOUTS,
  },
  compareLeftMode: {
    kind: 'enum',
    folder: 'Compare',
    label: 'left side',
    options: COMPARE_LEFT_MODES,
  },
  splitPosition: num('Compare', 'divider', 0.05, 0.95, 0.01),
  differenceGain: num('Compare', 'difference gain', 1, 64, 1),

  sigma: num('Enhancement', 'sigma (% of model radius)', 0, 10, 0.05),
  detailSigma: num('Enhancement', 'detail floor sigma_0 (% radius)', 0, 2, 0.01),
  lambdaSharp: num('Enhancement', 'lambda sharpen', -1, 8, 0.05),
  lambdaCurv: num('Enhancement', 'lambda curvature', 0, 4, 0.005),
  linkLambdas: {
    kind: 'boolean',
    folder: 'Enhancement',
    label: 'one lambda for both',
  },
  alpha: num('Enhancement', 'alpha', 0.1, 6, 0.05),
  curvatureMethod: {
    kind: 'enum',
    folder: 'Enhancement',
    label: 'curvature method',
    options: CURVATURE_METHODS,
  },
  hessianForeshortening: num('Enhancement', 'hessian foreshortening f', 0, 1, 0.05),
  curvatureRange: num('Enhancement', 'curvature view range', 0.1, 200, 0.1),
  reflectanceScaling: {
    kind: 'enum',
    folder: 'Enhancement',
    label: 'G applies to',
    options: REFLECTANCE_SCALING_SCOPES,
  },

  radianceEnhancement: num('Peer methods', 'radiance enhancement', 0, 1, 0.01),
  radianceInvert: {
    kind: 'boolean',
    folder: 'Peer methods',
    label: 'radiance invert',
  },
  radianceLitSpheres: {
    kind: 'boolean',
    folder: 'Peer methods',
    label: 'radiance lit spheres',
  },
  radianceTransition: num('Peer methods', 'radiance transition', 0, 1, 0.01),
  cavityRidge: num('Peer methods', 'cavity ridge', 0, 2, 0.01),
  cavityValley: num('Peer methods', 'cavity valley', 0, 2, 0.01),
  ...EXAGGERATED_SHADING_SCHEMA,

  ka: num('Blinn-Phong', 'Ka', 0, 1, 0.01),
  kd: num('Blinn-Phong', 'Kd', 0, 1, 0.01),
  ks: num('Blinn-Phong', 'Ks', 0, 1, 0.01),
  shininess: num('Blinn-Phong', 'shininess', 0, 1024, 1),
  ambientColor: color('Blinn-Phong', 'ambient colour'),
  diffuseColor: color('Blinn-Phong', 'diffuse colour'),
  specularColor: color('Blinn-Phong', 'specular colour'),

  toonQ: num('Toon', 'Q (levels)', 1, 16, 1),
  toonR: num('Toon', 'r', 0.05, 4, 0.05),
  toonAmbientWeight: num('Toon', 'ambient weight', 0, 1, 0.01),
  toonDiffuseWeight: num('Toon', 'diffuse weight', 0, 1, 0.01),
  toonBand1: num('Toon', 'band 1 above', 0, 2, 0.01),
  toonBand2: num('Toon', 'band 2 above', 0, 2, 0.01),
  toonBand3: num('Toon', 'band 3 above', 0, 2, 0.01),
  toonColor1: color('Toon', 'colour 1'),
  toonColor2: color('Toon', 'colour 2'),
  toonColor3: color('Toon', 'colour 3'),
  toonColor4: color('Toon', 'colour 4'),

  goochSurface: color('Gooch', 'surface k_d'),
  goochWarm: color('Gooch', 'warm k_yellow'),
  goochCool: color('Gooch', 'cool k_blue'),
  goochA: num('Gooch', 'a (cool)', 0, 1, 0.01),
  goochB: num('Gooch', 'b (warm)', 0, 1, 0.01),
  goochWarmOnLit: {
    kind: 'boolean',
    folder: 'Gooch',
    label: 'warm on lit side',
  },

  lightAzimuth: num('Light & view', 'light azimuth', -180, 180, 1),
  lightElevation: num('Light & view', 'light elevation', -90, 90, 1),
  lightFollowsCamera: {
    kind: 'boolean',
    folder: 'Light & view',
    label: 'light follows camera',
  },
  cameraAzimuth: num('Light & view', 'camera azimuth', -180, 180, 0.1),
  cameraElevation: num('Light & view', 'camera elevation', -89, 89, 0.1),
  cameraDistance: num('Light & view', 'camera distance', 1.05, 100, 0.01),
  background: color('Light & view', 'background'),

  lesson: { kind: 'text', folder: 'Lesson', label: 'lesson', options: BUILTIN_LESSON_IDS, maxLength: 2048 },
  lessonStep: num('Lesson', 'lesson step', 1, MAX_LESSON_STEPS, 1),
};

export const SETTING_KEYS = Object.keys(SETTINGS_SCHEMA) as ParameterKey[];
