/**
 * The URL query as a view of Settings: `?mode=<id>&model=<id>&<parameter>=<value>...`,
 * and `left.<parameter>=<value>` for the left side of a comparison.
 * `model` may also be a URL (`?model=https://...`): such a value is not a setting but a
 * model to download (see modelUrlFromQuery), and the address bar keeps it.
 */
import { SETTING_KEYS, SIDE_PARAMETER_KEYS, type Settings } from './Settings.ts';
import { PRESETS, type PresetId } from './presets.ts';
import { applyPatch, describeValue, validatePatch, type Warn } from './validateSettings.ts';

/** Keys that are not settings but are understood in the query. */
const NON_SETTING_KEYS = new Set(['v', 'preset', 'embed', 'origins', 'lessonNav', 'handout']);

/**
 * The version of the link format; links carry it as `v=`. A link without one is read as the
 * current version. v=1 gave the smoothing widths in mean edge lengths: those keys
 * (LEGACY_WIDTH_KEYS) are left out of the settings, and the viewer converts them once it
 * knows the mesh (app/legacyLink.ts, issue 24).
 */
export const STATE_VERSION = 2;

/** The widths that v=1 links gave in mean edge lengths, now per cent of the model radius. */
export const LEGACY_WIDTH_KEYS = ['sigma', 'exaggeratedSigma0'] as const;

/** The left side's own parameters are `left.<parameter>=<value>`. */
export const LEFT_PREFIX = 'left.';

export function linkVersion(params: URLSearchParams): number {
  return Number(params.get('v') ?? STATE_VERSION);
}

/** Whether the query is a link of an older format (its widths are converted: app/legacyLink.ts). */
export function isLegacyQuery(search: string): boolean {
  return linkVersion(new URLSearchParams(search)) < STATE_VERSION;
}

export function settingsFromQuery(search: string, defaults: Settings, warn: Warn): Settings {
  const params = new URLSearchParams(search);
  const version = linkVersion(params);
  if (!(version <= STATE_VERSION))
    warn(`link format v=${params.get('v')} is newer than this app's (${STATE_VERSION}); settings it does not know are ignored`);
  const legacy: ReadonlySet<string> = new Set(version < STATE_VERSION ? LEGACY_WIDTH_KEYS : []);
  let settings = { ...defaults };
  const preset = params.get('preset');
  if (preset !== null) {
    if (Object.hasOwn(PRESETS, preset)) settings = applyPatch(settings, PRESETS[preset as PresetId]);
    else warn(`unknown preset ${describeValue(preset)} ignored (known: ${Object.keys(PRESETS).join(', ')})`);
  }
  // no prototype: a key named __proto__ is kept as a key (and then refused by name)
  const raw: Record<string, unknown> = Object.create(null);
  const left: Record<string, string> = Object.create(null);
  for (const [key, value] of params) {
    if (key.startsWith(LEFT_PREFIX)) {
      if (!legacy.has(key.slice(LEFT_PREFIX.length))) left[key.slice(LEFT_PREFIX.length)] = value;
    } else if (!NON_SETTING_KEYS.has(key) && !legacy.has(key) && !(key === 'model' && looksLikeUrl(value))) raw[key] = value;
  }
  if (Object.keys(left).length > 0) raw.left = left;
  return applyPatch(settings, validatePatch(raw, warn));
}

/** Only the values that differ from the defaults, in schema order, so links stay short. */
export function queryFromSettings(settings: Settings, defaults: Settings): string {
  const params = new URLSearchParams();
  for (const key of SETTING_KEYS) {
    if (settings[key] !== defaults[key]) params.set(key, String(settings[key]));
  }
  for (const key of SIDE_PARAMETER_KEYS) {
    const value = settings.left[key];
    if (value !== undefined) params.set(`${LEFT_PREFIX}${key}`, String(value));
  }
  if (params.size > 0) params.set('v', String(STATE_VERSION));
  return params.toString();
}

/** A `model` value that is meant as an address, not a built-in id: has a scheme, or a slash. */
function looksLikeUrl(value: string): boolean {
  return /^[a-z][a-z0-9+.-]*:/i.test(value) || value.includes('/');
}

/** The `model` query value when it is an address (checked for http(s) by the loader), else null. */
export function modelUrlFromQuery(search: string): string | null {
  const value = new URLSearchParams(search).get('model');
  return value !== null && looksLikeUrl(value) ? value : null;
}

/** A settings query with `model=<url>` in place of the built-in model id. */
export function queryWithModelUrl(query: string, modelUrl: string | null): string {
  if (modelUrl === null) return query;
  const params = new URLSearchParams(query);
  params.set('model', modelUrl);
  return params.toString();
}
