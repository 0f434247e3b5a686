/**
 * The two sides of a comparison. The right side is the settings as they are; the left
 * side is the same view with its own mode and the parameters in `left` laid over them.
 */
import type { Settings } from './Settings.ts';
import { plainCounterpart, type ModeId } from './modes.ts';
import { applyPatch } from './validateSettings.ts';

export type CompareSide = 'left' | 'right';

export function leftMode(settings: Settings): ModeId {
  return settings.compareLeftMode === 'auto' ? plainCounterpart(settings.mode) : settings.compareLeftMode;
}

/** The full settings one side draws with. */
export function sideSettings(settings: Settings, side: CompareSide): Settings {
  if (side === 'right') return settings;
  return applyPatch({ ...settings, mode: leftMode(settings) }, settings.left);
}
