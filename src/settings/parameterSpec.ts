/**
 * How SETTINGS_SCHEMA describes one parameter: its kind, range or options, panel folder,
 * label and meaning. The GUI, the URL, the API and the docs tables read these.
 */

export interface ParamBase {
  label: string;
  /** What it does, in the method's terms: tooltips and README. */
  help: string;
  folder: 'Model' | 'Compare' | 'Enhancement' | 'Peer methods' | 'Blinn-Phong' | 'Toon' | 'Gooch' | 'Light & view';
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
export type ParamSpec = NumberParam | EnumParam | BooleanParam | ColorParam;

export const num = (folder: ParamBase['folder'], label: string, min: number, max: number, step: number, help: string): NumberParam => ({
  kind: 'number',
  folder,
  label,
  min,
  max,
  step,
  help,
});
export const color = (folder: ParamBase['folder'], label: string, help: string): ColorParam => ({ kind: 'color', folder, label, help });
