/**
 * The canvas's text alternative: which model, which mode (each side of a comparison), what
 * the colours mean, and where the camera and the light are. Pure, so tested in Node;
 * attachUi.ts writes it into the canvas's label and description on every change.
 */
import type { Settings } from '../settings/Settings.ts';
import { modeInfo, styleOf } from '../settings/modes.ts';
import { STYLE_TEXTS } from '../modes/texts.ts';

/** What each style's colours mean, as its folder says (src/modes/<style>/texts.ts). */
const COLOURS = new Map<string, (settings: Settings) => string>(STYLE_TEXTS.map((texts) => [texts.style, texts.colours]));
import { sideSettings } from '../settings/compareSides.ts';

function side(settings: Settings): string {
  const info = modeInfo(settings.mode);
  const enhanced = info.enhanced
    ? // the views (unlit) show n' itself; the lit styles also scale by G
      !styleOf(settings.mode).lit
      ? ', of the sharpened normals'
      : '; enhanced: the sharpened normals and curvature-scaled reflectance make ridges and valleys stand out'
    : '';
  return `${info.label}: ${COLOURS.get(info.style)!(settings)}${enhanced}`;
}

const round = (value: number) => Math.round(value);

/** A short name for the canvas's label: model and mode(s). */
export function viewLabel(settings: Settings, loadedModel: string | null): string {
  const model = loadedModel ?? settings.model;
  if (settings.compare === 'off') return `3D view of ${model}, ${modeInfo(settings.mode).label}`;
  const left = modeInfo(sideSettings(settings, 'left').mode).label;
  return `3D view of ${model}, ${settings.compare} comparison: ${left} and ${modeInfo(settings.mode).label}`;
}

/** The full description: model, each side's mode and colours, camera, light, and the keys. */
export function viewDescription(settings: Settings, loadedModel: string | null): string {
  const model = loadedModel ? `the loaded file ${loadedModel}` : `the built-in model ${settings.model}`;
  let shown: string;
  if (settings.compare === 'off') shown = side(settings);
  else if (settings.compare === 'difference')
    shown = `the difference of two modes, right ${modeInfo(settings.mode).label} minus left ${modeInfo(sideSettings(settings, 'left').mode).label}: grey where they agree, red where the right is brighter, blue where darker (gain ${settings.differenceGain})`;
  else
    shown = `${settings.compare === 'split' ? 'a split view' : 'two views side by side'}; left, ${side(sideSettings(settings, 'left'))}; right, ${side(settings)}`;
  const camera = `Seen from azimuth ${round(settings.cameraAzimuth)}°, elevation ${round(settings.cameraElevation)}°, at ${Number(settings.cameraDistance.toFixed(2))} model radii`;
  const light = `light at azimuth ${round(settings.lightAzimuth)}°, elevation ${round(settings.lightElevation)}°${settings.lightFollowsCamera ? ' from the camera' : ''}`;
  return `Shows ${model} in ${shown}. ${camera}; ${light}. Drag or the arrow keys orbit; scroll, pinch or + and - zoom; Shift+arrows move the light; a click, a tap or P probes a pixel, Ctrl+arrows move the probe; ? lists every key.`;
}
