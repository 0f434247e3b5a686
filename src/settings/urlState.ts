/** The URL query as a view of Settings: `?mode=<id>&model=<id>&<parameter>=<value>...`. */
import { SETTING_KEYS, type Settings } from './Settings.ts';
import { PRESETS, type PresetId } from './presets.ts';
import { applyPatch, validatePatch, type Warn } from './validateSettings.ts';

/** Keys that are not settings but are understood in the query. */
const NON_SETTING_KEYS = new Set(['preset', 'embed']);

export function settingsFromQuery(search: string, defaults: Settings, warn: Warn): Settings {
  const params = new URLSearchParams(search);
  let settings = { ...defaults };
  const preset = params.get('preset');
  if (preset !== null) {
    if (preset in PRESETS) settings = applyPatch(settings, PRESETS[preset as PresetId]);
    else warn(`unknown preset "${preset}" ignored (known: ${Object.keys(PRESETS).join(', ')})`);
  }
  const raw: Record<string, string> = {};
  for (const [key, value] of params) if (!NON_SETTING_KEYS.has(key)) raw[key] = value;
  return applyPatch(settings, validatePatch(raw, warn));
}

/** Only the values that differ from the defaults, in schema order, so links stay short. */
export function queryFromSettings(settings: Settings, defaults: Settings): string {
  const params = new URLSearchParams();
  for (const key of SETTING_KEYS) {
    if (settings[key] !== defaults[key]) params.set(key, String(settings[key]));
  }
  return params.toString();
}
