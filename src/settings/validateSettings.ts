/**
 * Reads untrusted values (URL strings, API patches) into Settings: unknown keys and
 * malformed values are dropped, numbers are clamped to their range, each with a warning.
 */
import { SETTINGS_SCHEMA, SIDE_PARAMETER_KEYS, type ParameterKey, type Settings, type SideOverrides, type ParamSpec } from './Settings.ts';

export type Warn = (message: string) => void;

const HEX_COLOR = /^#[0-9a-f]{6}$/i;

/** Parses one value for one key, or returns undefined (after a warning) when unusable. */
export function parseSettingValue(key: string, raw: unknown, warn: Warn): Settings[ParameterKey] | undefined {
  const spec: ParamSpec | undefined = (SETTINGS_SCHEMA as Record<string, ParamSpec>)[key];
  if (!spec) {
    warn(`unknown setting "${key}" ignored`);
    return undefined;
  }
  switch (spec.kind) {
    case 'number': {
      const value = typeof raw === 'number' ? raw : typeof raw === 'string' && raw.trim() !== '' ? Number(raw) : NaN;
      if (!Number.isFinite(value)) {
        warn(`setting "${key}": ${JSON.stringify(raw)} is not a finite number; ignored`);
        return undefined;
      }
      const clamped = Math.min(spec.max, Math.max(spec.min, value));
      if (clamped !== value) warn(`setting "${key}": ${value} is outside [${spec.min}, ${spec.max}]; clamped to ${clamped}`);
      return clamped;
    }
    case 'enum': {
      if (typeof raw === 'string' && spec.options.includes(raw)) return raw as Settings[ParameterKey];
      warn(`setting "${key}": ${JSON.stringify(raw)} is not one of ${spec.options.join(', ')}; ignored`);
      return undefined;
    }
    case 'boolean': {
      if (typeof raw === 'boolean') return raw;
      if (raw === 'true' || raw === '1') return true;
      if (raw === 'false' || raw === '0') return false;
      warn(`setting "${key}": ${JSON.stringify(raw)} is not true or false; ignored`);
      return undefined;
    }
    case 'color': {
      if (typeof raw === 'string' && HEX_COLOR.test(raw)) return raw.toLowerCase();
      if (typeof raw === 'string' && /^[0-9a-f]{6}$/i.test(raw)) return `#${raw.toLowerCase()}`;
      warn(`setting "${key}": ${JSON.stringify(raw)} is not a #rrggbb colour; ignored`);
      return undefined;
    }
  }
}

/** The valid part of an untrusted patch. */
export function validatePatch(patch: unknown, warn: Warn): Partial<Settings> {
  if (typeof patch !== 'object' || patch === null || Array.isArray(patch)) {
    warn('settings patch must be an object; ignored');
    return {};
  }
  const valid: Record<string, unknown> = {};
  for (const [key, raw] of Object.entries(patch)) {
    if (key === 'left') {
      const overrides = validateSideOverrides(raw, warn);
      if (overrides) valid.left = overrides;
      continue;
    }
    const value = parseSettingValue(key, raw, warn);
    if (value !== undefined) valid[key] = value;
  }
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
      warn(`setting "left.${key}": not a per-side parameter (the model, camera and light are shared); ignored`);
      continue;
    }
    const parsed = parseSettingValue(key, value, warn);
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
