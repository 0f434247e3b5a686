/**
 * How SETTINGS_SCHEMA describes one parameter: its kind, range or options, panel folder and
 * label. The GUI, the URL, the API and the docs tables read these; what it means is in
 * settingsHelp.ts.
 */

export interface ParamBase {
  label: string;
  folder: 'Model' | 'Compare' | 'Enhancement' | 'Peer methods' | 'Blinn-Phong' | 'Toon' | 'Gooch' | 'Light & view' | 'Lesson';
}
export interface NumberParam extends ParamBase {
  kind: 'number';
  min: number;
  max: number;
  step: number;
}
export interface EnumParam extends ParamBase {
  kind: 'enum';
  options: readonly string[];
}
export interface BooleanParam extends ParamBase {
  kind: 'boolean';
}
export interface ColorParam extends ParamBase {
  kind: 'color';
}
/** A named value (options), an address (http(s) URL or a path to a .json file), or '' for none. */
export interface TextParam extends ParamBase {
  kind: 'text';
  options: readonly string[];
  maxLength: number;
}
export type ParamSpec = NumberParam | EnumParam | BooleanParam | ColorParam | TextParam;

export const num = (folder: ParamBase['folder'], label: string, min: number, max: number, step: number): NumberParam => ({
  kind: 'number',
  folder,
  label,
  min,
  max,
  step,
});
export const color = (folder: ParamBase['folder'], label: string): ColorParam => ({ kind: 'color', folder, label });
