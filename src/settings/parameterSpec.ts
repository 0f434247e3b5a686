/**
 * How a parameter is declared, once: its kind, range or options, panel folder, label and
 * unit, its default, the seed student's value, and whether each side of a comparison has its
 * own. SETTINGS_SCHEMA (Settings.ts) is these declarations; the defaults, the seed preset,
 * the per-side keys, the URL, set() validation and the docs tables read them. Its tooltip
 * and when it acts on the picture are the panel's part (parameterPanel.ts), in a file of its
 * own beside it, so that the viewer's first download carries no texts (issue 14).
 */

/**
 * The panel's folders, in the panel's (and the schema's) order. A style folder may name a
 * panel folder of its own: it comes after the styles', before 'Light & view' (folderRank).
 */
export const FOLDERS = [
  'Model',
  'Compare',
  'Enhancement',
  'Peer methods',
  'Blinn-Phong',
  'Toon',
  'Gooch',
  'Light & view',
  'Lesson',
] as const;
export type Folder = (typeof FOLDERS)[number] | (string & {});

/** A folder's place in the panel: the listed ones in order, others just before 'Light & view'. */
export function folderRank(folder: Folder): number {
  const index = (FOLDERS as readonly string[]).indexOf(folder);
  return index < 0 ? FOLDERS.indexOf('Light & view') - 0.5 : index;
}

/** A colour as '#rrggbb', used as display values (no colour management, like the seed). */
export type HexColor = string;

export interface ParamBase {
  /** The panel's label, the unit in parentheses when it has one. */
  label: string;
  folder: Folder;
  unit?: string;
  /** Each side of a comparison has its own value (`left.<key>` in the URL). */
  perSide?: true;
  /** How a per-side parameter reaches the shader (ShadingMaterials); see ShaderUniform. */
  uniform?: ShaderUniform;
}
/**
 * A per-side number is the float uniform of its name, a colour the vec3 of its name; 'none'
 * for one the shader does not read (it chooses a define or the geometry). A boolean says how:
 * 'bool', 'float' (1 or 0) or 'sign' (-1 when true); `{ vector, component }` packs it into a vec3.
 */
export type ShaderUniform = 'none' | 'bool' | 'float' | 'sign' | { vector: string; component: 0 | 1 | 2 };
export interface NumberParam extends ParamBase {
  kind: 'number';
  min: number;
  max: number;
  step: number;
}
export interface EnumParam<O extends readonly string[] = readonly string[]> extends ParamBase {
  kind: 'enum';
  options: O;
}
export interface BooleanParam extends ParamBase {
  kind: 'boolean';
}
export interface ColorParam extends ParamBase {
  kind: 'color';
}
/** A named value (options), an address (http(s) URL or a path to a .json file), or '' for none. */
export interface TextParam<O extends readonly string[] = readonly string[]> extends ParamBase {
  kind: 'text';
  options: O;
  maxLength: number;
}
export type ParamSpec = NumberParam | EnumParam | BooleanParam | ColorParam | TextParam;

/** The value a parameter of this declaration holds. */
export type ValueOf<D> = D extends { kind: 'number' }
  ? number
  : D extends { kind: 'boolean' }
    ? boolean
    : D extends { kind: 'color' }
      ? HexColor
      : D extends { kind: 'text' }
        ? string
        : D extends { options: readonly (infer O)[] }
          ? O
          : never;

/**
 * The facts beside the range. `seed`: the seed student's value (the `seed` preset sets it);
 * `fromSeed`: the default is the seed's value, and the preset sets it back.
 */
export interface Facts<V> {
  default: V;
  seed?: V;
  fromSeed?: true;
  unit?: string;
  perSide?: true;
  uniform?: ShaderUniform;
}

export type Declared<P extends ParamSpec, V> = P & { default: V; seed?: V; fromSeed?: true };
export type ParameterDeclaration = Declared<ParamSpec, unknown>;

/** The spec with the facts; a unit is shown in the label. The facts' literal types stay (perSide: true). */
function declared<P extends ParamSpec, F extends Facts<unknown>>(spec: P, facts: F): P & Omit<F, 'unit'> {
  const { unit, ...rest } = facts;
  return { ...spec, ...(unit === undefined ? {} : { label: `${spec.label} (${unit})`, unit }), ...rest };
}

export const num = <const F extends Facts<number>>(folder: Folder, label: string, min: number, max: number, step: number, facts: F) =>
  declared({ kind: 'number' as const, folder, label, min, max, step }, facts);
export const choice = <const O extends readonly string[], const F extends Facts<O[number]>>(
  folder: Folder,
  label: string,
  options: O,
  facts: F,
) => declared({ kind: 'enum' as const, folder, label, options }, facts);
export const flag = <const F extends Facts<boolean>>(folder: Folder, label: string, facts: F) =>
  declared({ kind: 'boolean' as const, folder, label }, facts);
export const color = <const F extends Facts<HexColor>>(folder: Folder, label: string, facts: F) =>
  declared({ kind: 'color' as const, folder, label }, facts);
/** '' (none), one of the options, or an address (checked where it is used); at most maxLength characters. */
export const text = <const O extends readonly string[], const F extends Facts<string>>(
  folder: Folder,
  label: string,
  options: O,
  maxLength: number,
  facts: F,
) => declared({ kind: 'text' as const, folder, label, options, maxLength }, facts);
