/**
 * Which settings act on the picture now, so that the panel shows only those: a parameter of
 * the toon style means nothing in Gooch mode, tessellation nothing for a scanned model.
 * Only the panel asks; the URL and the API accept every key whatever the mode, as a link
 * may set a parameter for a mode it switches to later.
 */
import { SIDE_PARAMETER_KEYS, type ParameterKey, type Settings } from './Settings.ts';
import { modeInfo, modeNeeds, scalesReflectance } from './modes.ts';
import { sideSettings, type CompareSide } from './compareSides.ts';
import { TEST_SURFACE_IDS } from '../models/curvatureTestSurfaces.ts';

/** shown: acts now. disabled: would act, but another setting overrides it. hidden: does not act. */
export type Applicability = 'shown' | 'disabled' | 'hidden';

export interface PanelContext {
  /** The side of a comparison the panel's shading parameters edit. */
  editedSide: CompareSide;
  /** A file or URL model is shown instead of the built-in one. */
  loadedFile: boolean;
}

const SIDE_KEYS: ReadonlySet<string> = new Set(SIDE_PARAMETER_KEYS);
const GENERATED_MODELS: ReadonlySet<string> = new Set(TEST_SURFACE_IDS);

/** Whether a shading parameter acts on one side's picture (its mode, estimator, scope). */
function actsOnSide(key: ParameterKey, side: Settings): Applicability {
  const { style } = modeInfo(side.mode);
  const needs = modeNeeds(side.mode);
  const scaled = scalesReflectance(side.mode, side.reflectanceScaling);
  const curvature = style === 'curvature-view' || scaled;
  const shown = (condition: boolean): Applicability => (condition ? 'shown' : 'hidden');
  switch (key) {
    case 'sigma':
    case 'detailSigma':
    case 'lambdaSharp':
      return shown(needs.smoothedNormal);
    case 'reflectanceScaling':
      return shown(needs.reflectanceScaling);
    case 'linkLambdas':
    case 'alpha':
      return shown(scaled);
    case 'lambdaCurv':
      // linked: lambda sharpen is used for the curvature mapping too
      return scaled ? (side.linkLambdas ? 'disabled' : 'shown') : 'hidden';
    case 'curvatureMethod':
      return shown(curvature);
    case 'hessianForeshortening':
      return shown(curvature && side.curvatureMethod === 'hessian');
    case 'curvatureRange':
      return shown(style === 'curvature-view');
    case 'radianceEnhancement':
    case 'radianceInvert':
    case 'radianceLitSpheres':
      return shown(style === 'radiance-scaling');
    case 'radianceTransition':
      return shown(style === 'radiance-scaling' && side.radianceLitSpheres);
    case 'cavityRidge':
    case 'cavityValley':
      return shown(style === 'screen-space-cavity');
    case 'exaggeratedScales':
    case 'exaggeratedSigma0':
    case 'exaggeratedContribution':
    case 'exaggeration':
      return shown(style === 'exaggerated-shading');
    case 'diffuseColor': // exaggerated shading's colour is its shade times L_d
      return shown(style === 'lambert' || style === 'blinn-phong' || needs.normalBuffer || style === 'exaggerated-shading');
    case 'ka':
    case 'kd':
    case 'ambientColor':
      return shown(style === 'lambert' || style === 'blinn-phong' || needs.normalBuffer);
    case 'ks':
    case 'specularColor':
      return shown(style === 'blinn-phong' || style === 'gooch' || style === 'screen-space-cavity');
    case 'shininess':
      return shown(style === 'blinn-phong' || style === 'gooch' || style === 'toon' || style === 'screen-space-cavity');
    case 'lightAzimuth':
    case 'lightElevation':
    case 'lightFollowsCamera':
      return shown(style !== 'normal-view' && style !== 'curvature-view' && style !== 'mask-view');
    default:
      if (key.startsWith('toon')) return shown(style === 'toon');
      if (key.startsWith('gooch')) return shown(style === 'gooch');
      return 'shown';
  }
}

export function applicability(key: ParameterKey, settings: Settings, context: PanelContext): Applicability {
  const comparing = settings.compare !== 'off';
  switch (key) {
    case 'tessellation':
      return !context.loadedFile && GENERATED_MODELS.has(settings.model) ? 'shown' : 'hidden';
    case 'creaseAngle':
      return settings.creases === 'off' ? 'hidden' : 'shown';
    case 'compareLeftMode':
      return comparing ? 'shown' : 'hidden';
    case 'splitPosition':
      return settings.compare === 'split' ? 'shown' : 'hidden';
    case 'differenceGain':
      return settings.compare === 'difference' ? 'shown' : 'hidden';
    case 'lessonStep':
      return settings.lesson === '' ? 'hidden' : 'shown';
    default:
      break;
  }
  // the panel edits one side's shading parameters; the light is shared by both sides shown
  if (SIDE_KEYS.has(key)) return actsOnSide(key, sideSettings(settings, comparing ? context.editedSide : 'right'));
  const sides: CompareSide[] = comparing ? ['left', 'right'] : ['right'];
  const each = sides.map((side) => actsOnSide(key, sideSettings(settings, side)));
  return each.includes('shown') ? 'shown' : each.includes('disabled') ? 'disabled' : 'hidden';
}
