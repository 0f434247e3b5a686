/**
 * The Markdown tables that come from code: the modes (src/settings/modes.ts), every
 * parameter (SETTINGS_SCHEMA with DEFAULT_SETTINGS) and the seed preset. `npm run docs`
 * writes them into the marked regions of README.md and docs/*.md; `npm run docs:check`
 * fails when a region differs, so the docs cannot drift from the code by hand.
 */
import { MODE_IDS, MODES, modeNeeds, scalesReflectance, type ModeInfo } from '../../src/settings/modes.ts';
import { SETTINGS_SCHEMA, SETTING_KEYS, SIDE_PARAMETER_KEYS, type ParamSpec, type ParameterKey } from '../../src/settings/Settings.ts';
import { DEFAULT_SETTINGS, SEED_PRESET } from '../../src/settings/presets.ts';
import { SETTINGS_HELP } from '../../src/settings/settingsHelp.ts';

/** A table cell: `|` would end the cell, a line break the row. */
const cell = (text: string): string => text.replace(/\|/g, '\\|').replace(/\s*\n\s*/g, ' ');
const code = (text: string): string => `\`${text}\``;
const row = (cells: readonly string[]): string => `| ${cells.map(cell).join(' | ')} |`;
const table = (header: readonly string[], rows: readonly (readonly string[])[]): string =>
  [row(header), row(header.map(() => '---')), ...rows.map(row)].join('\n');

/** 1e6 and 1e-6 as such, 1.05 and 1024 as written. */
export function formatNumber(value: number): string {
  const magnitude = Math.abs(value);
  if (value !== 0 && (magnitude >= 1e5 || magnitude < 1e-3)) return value.toExponential().replace('e+', 'e');
  return String(value);
}

function formatValue(value: unknown): string {
  if (typeof value === 'number') return formatNumber(value);
  if (typeof value === 'string') return code(value === '' ? "''" : value);
  return code(String(value));
}

/** The allowed values: a number range, the options (a mode id standing for all eleven), ... */
function formatRange(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number':
      return `${formatNumber(spec.min)} .. ${formatNumber(spec.max)}`;
    case 'boolean':
      return 'true, false';
    case 'color':
      return code('#rrggbb');
    case 'text':
      return [code("''"), ...spec.options.map(code), 'the address of a .json file'].join(', ');
    case 'enum': {
      const allModes = MODE_IDS.every((id) => spec.options.includes(id));
      if (!allModes) return spec.options.map(code).join(', ');
      const others = spec.options.filter((option) => !(MODE_IDS as readonly string[]).includes(option));
      return [...others.map(code), 'a mode id'].join(' or ');
    }
  }
}

/** Keys 0-9 in order, then letters, as the seed numbered its subroutines. */
function byKey(a: ModeInfo, b: ModeInfo): number {
  const digit = (m: ModeInfo) => /^\d$/.test(m.key);
  if (digit(a) !== digit(b)) return digit(a) ? -1 : 1;
  return a.key.localeCompare(b.key);
}

function reflectanceScalingCell(mode: ModeInfo): string {
  if (!modeNeeds(mode.id).reflectanceScaling) return 'no';
  return scalesReflectance(mode.id, 'blinn-phong-only') ? 'yes' : 'yes, unless `reflectanceScaling` is `blinn-phong-only`';
}

export function modesTable(): string {
  const rows = [...MODES].sort(byKey).map((mode) => {
    const needs = modeNeeds(mode.id);
    const normal = mode.enhanced ? "sharpened n'" : 'n';
    return [
      code(mode.key.toUpperCase()),
      code(mode.id),
      mode.label,
      needs.curvature ? `${normal}, its curvature` : normal,
      reflectanceScalingCell(mode),
    ];
  });
  return table(['key', 'id', 'name', 'uses', 'G (reflectance scaling)'], rows);
}

/** One table per panel folder, in the schema's order, then the parameters a comparison side may set. */
export function parametersTable(): string {
  const folders = [...new Set(SETTING_KEYS.map((key) => SETTINGS_SCHEMA[key].folder))];
  const sections = folders.map((folder) => {
    const keys = SETTING_KEYS.filter((key) => SETTINGS_SCHEMA[key].folder === folder);
    const rows = keys.map((key) => {
      const spec = SETTINGS_SCHEMA[key];
      return [code(key), spec.label, formatRange(spec), formatValue(DEFAULT_SETTINGS[key]), SETTINGS_HELP[key]];
    });
    return `**${folder}**\n\n${table(['name', 'panel label', 'values', 'default', 'meaning'], rows)}`;
  });
  const side = `Each side of a comparison may set its own ${SIDE_PARAMETER_KEYS.map(code).join(', ')}: ` +
    `${code('left.<name>')} in the URL, ${code('left: { <name>: value }')} in the API.`;
  return [...sections, side].join('\n\n');
}

/** The settings the seed preset changes from the defaults. */
export function seedPresetTable(): string {
  const keys = (Object.keys(SEED_PRESET) as ParameterKey[]).filter((key) => SEED_PRESET[key] !== DEFAULT_SETTINGS[key]);
  return table(['name', 'default', '`?preset=seed`'], keys.map((key) => [code(key), formatValue(DEFAULT_SETTINGS[key]), formatValue(SEED_PRESET[key])]));
}

/** Region name -> its Markdown. */
export function docTables(): Map<string, string> {
  return new Map([
    ['modes', modesTable()],
    ['parameters', parametersTable()],
    ['seed-preset', seedPresetTable()],
  ]);
}
