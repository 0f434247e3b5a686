/**
 * Named starting points: the project's default look and the seed student's choices, both
 * read from the parameters' declarations (their `default` and `seed`).
 */
import { SETTINGS_SCHEMA, SETTING_KEYS, type ParameterKey, type Settings } from './Settings.ts';

const declared = (value: (key: ParameterKey) => unknown, keys: readonly ParameterKey[]): Record<string, unknown> =>
  Object.fromEntries(keys.map((key) => [key, value(key)]));

// The saved state's key order (the settings' JSON in an exported PNG) predates the schema's:
// model scale and up axis first, and `left` after the left side's mode.
const MODEL_FIRST: readonly ParameterKey[] = ['mode', 'model', 'tessellation', 'modelScale', 'upAxis'];
const STORED_ORDER = [...MODEL_FIRST, ...SETTING_KEYS.filter((key) => !MODEL_FIRST.includes(key))];
const defaults = Object.entries(declared((key) => SETTINGS_SCHEMA[key].default, STORED_ORDER)).flatMap((entry) =>
  entry[0] === 'compareLeftMode' ? [entry, ['left', Object.freeze({})]] : [entry],
);

export const DEFAULT_SETTINGS: Readonly<Settings> = Object.freeze(Object.fromEntries(defaults) as Settings);

/** The student's choices: one lambda for both uses, G in Blinn-Phong only, his curvature. */
export const SEED_PRESET: Partial<Settings> = declared(
  (key) => {
    const spec = SETTINGS_SCHEMA[key] as { default: unknown; seed?: unknown };
    return spec.seed ?? spec.default;
  },
  SETTING_KEYS.filter((key) => 'seed' in SETTINGS_SCHEMA[key] || 'fromSeed' in SETTINGS_SCHEMA[key]),
) as Partial<Settings>;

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
