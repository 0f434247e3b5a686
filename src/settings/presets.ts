/** Named starting points: the project's default look and the seed student's choices. */
import type { Settings } from './Settings.ts';
import { EXAGGERATED_SHADING_DEFAULTS } from './exaggeratedShadingSettings.ts';

const seedColors = {
  ka: 0.1,
  kd: 0.6,
  ks: 0.3,
  shininess: 32,
  ambientColor: '#cce6ff',
  diffuseColor: '#ffcc33',
  specularColor: '#ffff1a',
  toonQ: 4,
  toonR: 0.9,
  toonAmbientWeight: 0.1,
  toonDiffuseWeight: 0.9,
  toonBand1: 0.95,
  toonBand2: 0.5,
  toonBand3: 0.25,
  toonColor1: '#ffcc66',
  toonColor2: '#998033',
  toonColor3: '#66661a',
  toonColor4: '#331a1a',
  goochSurface: '#a6a6a6',
  goochWarm: '#4c4c00',
  goochCool: '#00008c',
  goochA: 0.25,
  goochB: 0.5,
  goochWarmOnLit: true,
} satisfies Partial<Settings>;

export const DEFAULT_SETTINGS: Readonly<Settings> = Object.freeze({
  mode: 'enhanced-blinn-phong',
  model: 'bumpy',
  tessellation: 40_000,
  modelScale: 1,
  upAxis: 'y',
  // Measured (docs/creases.md): at 60 degrees 'auto' splits fandisk and no scan or built-in model.
  creases: 'auto',
  creaseAngle: 60,
  compare: 'off',
  compareLeftMode: 'auto',
  left: Object.freeze({}),
  splitPosition: 0.5,
  differenceGain: 4,
  sigma: 2.8,
  detailSigma: 0,
  lambdaSharp: 2,
  lambdaCurv: 0.08,
  linkLambdas: false,
  alpha: 2,
  curvatureMethod: 'vertex',
  hessianForeshortening: 0,
  curvatureRange: 10,
  reflectanceScaling: 'all-styles',
  // MeshLab's radiance-scaling default; Blender's Workbench curvature defaults
  radianceEnhancement: 0.5,
  radianceInvert: false,
  radianceLitSpheres: false, // Lambertian, which the comparison with the paper needs; MeshLab opens with two lit spheres
  radianceTransition: 0.5,
  cavityRidge: 1,
  cavityValley: 1,
  ...EXAGGERATED_SHADING_DEFAULTS,
  ...seedColors,
  // Light from the seed's point light at (5, 10, 10), as a direction relative to the view.
  lightAzimuth: 27,
  lightElevation: 42,
  lightFollowsCamera: true,
  cameraAzimuth: 0,
  cameraElevation: 0,
  cameraDistance: 3.6,
  background: '#4275fa',
  lesson: '',
  lessonStep: 1,
});

/** The student's choices: one lambda for both uses, G in Blinn-Phong only, his curvature. */
export const SEED_PRESET: Partial<Settings> = {
  ...seedColors,
  sigma: 0,
  detailSigma: 0,
  lambdaSharp: 1.1,
  lambdaCurv: 1.1,
  linkLambdas: true,
  alpha: 2,
  curvatureMethod: 'seed',
  curvatureRange: 1,
  reflectanceScaling: 'blinn-phong-only',
  lightAzimuth: 27,
  lightElevation: 42,
  lightFollowsCamera: false,
  background: '#4275fa',
};

/** A teaching view: the paper's enhanced Blinn-Phong (right) beside radiance scaling (left) on the bunny. */
export const COMPARE_METHODS_PRESET: Partial<Settings> = {
  model: 'bunny',
  // The built-in bunny (3.6k triangles, mean edge 5.8 % of its radius) cannot carry the
  // default 2.8 % (0.49 of its edges: n_s would be its one-ring normal, the mask ~0);
  // 10 % (the largest) is 1.7 of its edges, near the 2 edges it had before sigma was in model units (docs/scale.md)
  sigma: 10,
  mode: 'enhanced-blinn-phong',
  compare: 'side-by-side',
  compareLeftMode: 'radiance-scaling',
};

export const PRESETS = {
  default: DEFAULT_SETTINGS as Partial<Settings>,
  seed: SEED_PRESET,
  'compare-methods': COMPARE_METHODS_PRESET,
} as const;
export type PresetId = keyof typeof PRESETS;

/**
 * The "frame" action: the model seen from a 3/4 angle (front-right, from above) at the
 * default distance, which fits it in the view whatever its size.
 */
export const FRAME_VIEW = {
  cameraAzimuth: 35,
  cameraElevation: 25,
  cameraDistance: DEFAULT_SETTINGS.cameraDistance,
} as const satisfies Partial<Settings>;
