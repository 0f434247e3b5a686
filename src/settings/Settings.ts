/**
 * The one typed settings object. The GUI, the URL and the automation API all read and
 * write it through SETTINGS_SCHEMA: every parameter's declaration (parameterSpec.ts), from
 * the shared folders (parameters/) and from the style folders (src/modes/<style>/), in the
 * panel's folder order. Settings, the defaults, the seed preset and the per-side keys are
 * derived from it; what each parameter means and when it acts is parameterPanel.ts's.
 */
import { STYLES } from '../modes/index.ts';
import { folderRank, type ParamSpec, type ValueOf } from './parameterSpec.ts';
import { MODEL_PARAMETERS } from './parameters/model.ts';
import { COMPARE_PARAMETERS } from './parameters/compare.ts';
import { ENHANCEMENT_PARAMETERS } from './parameters/enhancement.ts';
import { LIGHT_AND_VIEW_PARAMETERS } from './parameters/lightAndView.ts';
import { LESSON_PARAMETERS } from './parameters/lesson.ts';

export type { ParamSpec, HexColor } from './parameterSpec.ts';
export { MODEL_IDS, UP_AXES } from './parameters/model.ts';
export { COMPARE_LAYOUTS, COMPARE_LEFT_MODES } from './parameters/compare.ts';
export { CURVATURE_METHODS, REFLECTANCE_SCALING_SCOPES } from './parameters/enhancement.ts';
export { BUILTIN_LESSON_IDS, MAX_LESSON_STEPS } from './parameters/lesson.ts';

type Union<T> = (T extends unknown ? (x: T) => void : never) extends (x: infer I) => void ? I : never;
type StyleParameters = Union<(typeof STYLES)[number]['parameters']>;

const STYLE_PARAMETERS = Object.assign({}, ...STYLES.map((style) => style.parameters)) as StyleParameters;

const DECLARED = {
  ...MODEL_PARAMETERS,
  ...COMPARE_PARAMETERS,
  ...ENHANCEMENT_PARAMETERS,
  ...STYLE_PARAMETERS,
  ...LIGHT_AND_VIEW_PARAMETERS,
  ...LESSON_PARAMETERS,
};
type Declarations = typeof DECLARED;

/** The settings that are single parameters (everything but the left side's overrides). */
export type ParameterKey = keyof Declarations;

export type Settings = { [K in ParameterKey]: ValueOf<Declarations[K]> } & {
  /** The left side's own shading parameters; a key absent here follows the right side. */
  left: SideOverrides;
};

/** In the panel's folder order, each folder's parameters in the order they are declared. */
export const SETTING_KEYS = (Object.keys(DECLARED) as ParameterKey[]).sort(
  (a, b) => folderRank(DECLARED[a].folder) - folderRank(DECLARED[b].folder),
);

export const SETTINGS_SCHEMA: { readonly [K in ParameterKey]: Declarations[K] & ParamSpec } = Object.fromEntries(
  SETTING_KEYS.map((key) => [key, DECLARED[key]]),
) as never;

export type ModelId = Settings['model'];
export type UpAxis = Settings['upAxis'];
export type CompareLayout = Settings['compare'];
export type CompareLeftMode = Settings['compareLeftMode'];
export type CurvatureMethod = Settings['curvatureMethod'];
export type ReflectanceScalingScope = Settings['reflectanceScaling'];

/**
 * What each side of a comparison may set for itself: every shading parameter (declared
 * perSide). The model, camera, light and background are shared, so that both sides show the same view.
 */
export type SideParameterKey = { [K in ParameterKey]: Declarations[K] extends { perSide: true } ? K : never }[ParameterKey];
export type SideOverrides = Partial<Pick<Settings, SideParameterKey>>;
export const SIDE_PARAMETER_KEYS = SETTING_KEYS.filter((key) => SETTINGS_SCHEMA[key].perSide === true) as SideParameterKey[];
