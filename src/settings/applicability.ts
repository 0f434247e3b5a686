/**
 * Which settings act on the picture now, so that the panel shows only those: a parameter of
 * the toon style means nothing in Gooch mode, tessellation nothing for a scanned model.
 * Each parameter's declaration says when (parameterPanel.ts); this only reads them. Only the
 * panel asks; the URL and the API accept every key whatever the mode, as a link may set a
 * parameter for a mode it switches to later.
 */
import { SIDE_PARAMETER_KEYS, type ParameterKey, type Settings } from './Settings.ts';
import { modeInfo, modeNeeds, scalesReflectance, styleOf, type ShadingStyle } from './modes.ts';
import { STYLES } from '../modes/index.ts';
import { STYLE_TEXTS } from '../modes/texts.ts';
import { sideSettings, type CompareSide } from './compareSides.ts';
import { PARAMETER_PANEL } from './settingsHelp.ts';
import type { Applicability, PanelContext, SideView } from './parameterPanel.ts';

export type { Applicability, PanelContext } from './parameterPanel.ts';

const SIDE_KEYS: ReadonlySet<string> = new Set(SIDE_PARAMETER_KEYS);

function viewOf(settings: Settings): SideView {
  const style = styleOf(settings.mode);
  const needs = modeNeeds(settings.mode);
  const scaled = scalesReflectance(settings.mode, settings.reflectanceScaling);
  return {
    settings,
    mode: modeInfo(settings.mode),
    style,
    sharpens: needs.smoothedNormal,
    reflectanceScaling: needs.reflectanceScaling,
    scaled,
    curvature: style.showsCurvature === true || scaled,
  };
}

/** The styles that read a parameter of a style folder (its own, and those that use it); null for a shared one. */
function stylesReading(key: string): ReadonlySet<ShadingStyle> | null {
  if (!readersOf.has(key)) readersOf.set(key, findReaders(key));
  return readersOf.get(key)!;
}
const readersOf = new Map<string, ReadonlySet<ShadingStyle> | null>();
function findReaders(key: string): ReadonlySet<ShadingStyle> | null {
  const own = STYLES.filter((style) => Object.hasOwn(style.parameters, key)).map((style) => style.style);
  const using = STYLE_TEXTS.filter((texts) => texts.uses?.includes(key) === true).map((texts) => texts.style as ShadingStyle);
  return own.length + using.length > 0 ? new Set([...own, ...using]) : null;
}

/** Whether a parameter acts on one side's picture (its mode, estimator, scope). */
function actsOnSide(key: ParameterKey, side: Settings): Applicability {
  const readers = stylesReading(key);
  if (readers !== null && !readers.has(modeInfo(side.mode).style)) return 'hidden';
  const acts = PARAMETER_PANEL[key].actsOn?.(viewOf(side)) ?? true;
  return acts === true ? 'shown' : acts === false ? 'hidden' : acts;
}

export function applicability(key: ParameterKey, settings: Settings, context: PanelContext): Applicability {
  const { shownWhen } = PARAMETER_PANEL[key];
  if (shownWhen) return shownWhen(settings, context) ? 'shown' : 'hidden';
  const comparing = settings.compare !== 'off';
  // the panel edits one side's shading parameters; the light is shared by both sides shown
  if (SIDE_KEYS.has(key)) return actsOnSide(key, sideSettings(settings, comparing ? context.editedSide : 'right'));
  const sides: CompareSide[] = comparing ? ['left', 'right'] : ['right'];
  const each = sides.map((side) => actsOnSide(key, sideSettings(settings, side)));
  return each.includes('shown') ? 'shown' : each.includes('disabled') ? 'disabled' : 'hidden';
}
