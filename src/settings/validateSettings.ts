/**
 * Reads untrusted values (URL strings, API patches) into Settings: unknown keys and
 * malformed values are dropped, numbers are clamped to their range, each with a warning.
 */
import { SETTINGS_SCHEMA, SIDE_PARAMETER_KEYS, type ParameterKey, type Settings, type SideOverrides, type ParamSpec } from './Settings.ts';

export type Warn = (message: string) => void;

const HEX_COLOR = /^#[0-9a-f]{6}$/i;

/** Warnings per patch (or URL); the rest are counted in one last warning. */
export const MAX_WARNINGS_PER_PATCH = 10;
/** How much of an untrusted value a message echoes. */
const MAX_ECHO = 80;

/** An untrusted value as a message quotes it: its real value (NaN, Infinity), shortened. */
export function describeValue(raw: unknown): string {
  let text: string;
  if (typeof raw === 'string') text = JSON.stringify(raw.length > MAX_ECHO ? `${raw.slice(0, MAX_ECHO)}…` : raw);
  else if (typeof raw === 'number' || typeof raw === 'boolean' || typeof raw === 'bigint' || raw === undefined || raw === null)
    text = String(raw);
  else if (Array.isArray(raw)) text = `an array of ${raw.length}`;
  else text = `an ${typeof raw}`;
  return text.length > MAX_ECHO + 4 ? `${text.slice(0, MAX_ECHO)}…` : text;
}

/** A setting key as found in the schema: own properties only, never Object.prototype's members. */
export function schemaEntry(key: string): ParamSpec | undefined {
  return Object.hasOwn(SETTINGS_SCHEMA, key) ? (SETTINGS_SCHEMA as Record<string, ParamSpec>)[key] : undefined;
}

/** Passes on the first `limit` warnings; `finish()` adds one that counts the others. */
export function cappedWarn(warn: Warn, limit = MAX_WARNINGS_PER_PATCH): { warn: Warn; finish: () => void } {
  let count = 0;
  return {
    warn: (message) => {
      if (++count <= limit) warn(message);
    },
    finish: () => {
      if (count > limit) warn(`${count - limit} more warnings like these not shown`);
      count = 0;
    },
  };
}

/** Parses one value for one key, or returns undefined (after a warning) when unusable. */
export function parseSettingValue(key: string, raw: unknown, warn: Warn): Settings[ParameterKey] | undefined {
  const spec = schemaEntry(key);
  if (!spec) {
    warn(`unknown setting ${describeValue(key)} ignored`);
    return undefined;
  }
  switch (spec.kind) {
    case 'number': {
      const value = typeof raw === 'number' ? raw : typeof raw === 'string' && raw.trim() !== '' ? Number(raw) : NaN;
      if (!Number.isFinite(value)) {
        warn(`setting "${key}": ${describeValue(raw)} is not a finite number; ignored`);
        return undefined;
      }
      const clamped = Math.min(spec.max, Math.max(spec.min, value));
      if (clamped !== value) warn(`setting "${key}": ${value} is outside [${spec.min}, ${spec.max}]; clamped to ${clamped}`);
      return clamped;
    }
    case 'enum': {
      if (typeof raw === 'string' && spec.options.includes(raw)) return raw as Settings[ParameterKey];
      warn(`setting "${key}": ${describeValue(raw)} is not one of ${spec.options.join(', ')}; ignored`);
      return undefined;
    }
    case 'boolean': {
      if (typeof raw === 'boolean') return raw;
      if (raw === 'true' || raw === '1') return true;
      if (raw === 'false' || raw === '0') return false;
      warn(`setting "${key}": ${describeValue(raw)} is not true or false; ignored`);
      return undefined;
    }
    case 'color': {
      if (typeof raw === 'string' && HEX_COLOR.test(raw)) return raw.toLowerCase();
      if (typeof raw === 'string' && /^[0-9a-f]{6}$/i.test(raw)) return `#${raw.toLowerCase()}`;
      warn(`setting "${key}": ${describeValue(raw)} is not a #rrggbb colour; ignored`);
      return undefined;
    }
    case 'text': {
      if (typeof raw === 'string' && raw.length <= spec.maxLength && (raw === '' || spec.options.includes(raw) || isAddress(raw)))
        return raw;
      warn(`setting "${key}": ${describeValue(raw)} is not one of ${spec.options.join(', ')}, nor the address of a .json file; ignored`);
      return undefined;
    }
  }
}

/** An http(s) URL, or a relative path to a .json file (checked again, and fetched, where it is used). */
function isAddress(raw: string): boolean {
  return /^https?:\/\/\S+$/i.test(raw) || /^[\w./-]+\.json$/i.test(raw);
}

/** The valid part of an untrusted patch. */
export function validatePatch(patch: unknown, warnEach: Warn): Partial<Settings> {
  if (typeof patch !== 'object' || patch === null || Array.isArray(patch)) {
    warnEach('settings patch must be an object; ignored');
    return {};
  }
  const { warn, finish } = cappedWarn(warnEach);
  const valid: Record<string, unknown> = {};
  for (const [key, raw] of Object.entries(patch)) {
    if (key === 'left') {
      const overrides = validateSideOverrides(raw, warn);
      if (overrides) valid.left = overrides;
      continue;
    }
    const value = parseSettingValue(key, raw, warn);
    // parseSettingValue knows only the schema's own keys, so `key` is never __proto__ here
    if (value !== undefined) valid[key] = value;
  }
  finish();
  return valid as Partial<Settings>;
}

const SIDE_KEYS: ReadonlySet<string> = new Set(SIDE_PARAMETER_KEYS);

/** The left side's own parameters: an object of per-side keys, each checked like a setting. */
export function validateSideOverrides(raw: unknown, warn: Warn): SideOverrides | undefined {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) {
    warn('setting "left" must be an object of the left side\'s parameters; ignored');
    return undefined;
  }
  const valid: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(raw)) {
    if (!SIDE_KEYS.has(key)) {
      warn(`setting ${describeValue(`left.${key}`)}: not a per-side parameter (the model, camera and light are shared); ignored`);
      continue;
    }
    // the messages name the key as the URL spells it
    const parsed = parseSettingValue(key, value, (message) => warn(message.replace(`"${key}"`, `"left.${key}"`)));
    if (parsed !== undefined) valid[key] = parsed;
  }
  return valid as SideOverrides;
}

/**
 * Applies a valid patch, keeping the derived constraint of the seed's single lambda.
 * `left` is replaced as a whole: it is the complete set of the left side's own values.
 */
export function applyPatch(base: Settings, patch: Partial<Settings>): Settings {
  const next = { ...base, ...patch, left: { ...(patch.left ?? base.left) } };
  if (next.linkLambdas) {
    if (patch.lambdaCurv !== undefined && patch.lambdaSharp === undefined) next.lambdaSharp = next.lambdaCurv;
    else next.lambdaCurv = clampToRange('lambdaCurv', next.lambdaSharp);
  }
  return next;
}

function clampToRange(key: ParameterKey, value: number): number {
  const spec = SETTINGS_SCHEMA[key];
  return spec.kind === 'number' ? Math.min(spec.max, Math.max(spec.min, value)) : value;
}
