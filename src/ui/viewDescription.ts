/**
 * The canvas's text alternative: which model, which mode (each side of a comparison), what
 * the colours mean, and where the camera and the light are. Pure, so tested in Node;
 * attachUi.ts writes it into the canvas's label and description on every change.
 */
import type { Settings } from '../settings/Settings.ts';
import { modeInfo, type ShadingStyle } from '../settings/modes.ts';
import { sideSettings } from '../settings/compareSides.ts';

const COLOURS: Record<ShadingStyle, (settings: Settings) => string> = {
  lambert: () => 'grey diffuse shading: brighter where the surface faces the light',
  'blinn-phong': () =>
    'diffuse shading with highlights: brighter where the surface faces the light, white highlights where it mirrors the light to you',
  toon: (s) => `cartoon shading: ${s.toonQ} flat bands of colour, lighter where the surface faces the light`,
  gooch: () => 'Gooch shading: warm colour where the surface faces the light, cool colour where it turns away',
  'normal-view': () => 'the surface direction as colour: red for right, green for up, blue towards you',
  'curvature-view': (s) =>
    `curvature on a diverging map: red convex, blue concave, grey flat (mean curvature × model radius, full colour at ±${Number(s.curvatureRange.toPrecision(3))})`,
  'mask-view': () =>
    'the unsharp mask n − n_s as colour: grey where the surface is smooth at the scale sigma, coloured where detail finer than sigma bends it',
  'radiance-scaling': () => 'shading made brighter on convex and darker in concave parts (radiance scaling)',
  'screen-space-cavity': () => 'ridges lightened and cavities darkened from the on-screen normals (cavity shading)',
  'exaggerated-shading': () => 'light exaggerated at several scales of detail, so small relief shows (exaggerated shading)',
};

function side(settings: Settings): string {
  const info = modeInfo(settings.mode);
  const enhanced = info.enhanced
    ? info.style === 'curvature-view' || info.style === 'normal-view' || info.style === 'mask-view'
      ? ', of the sharpened normals'
      : '; enhanced: the sharpened normals and curvature-scaled reflectance make ridges and valleys stand out'
    : '';
  return `${info.label}: ${COLOURS[info.style](settings)}${enhanced}`;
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
