/**
 * What an exported PNG says about itself: its file name (the state in short form), its
 * title and caption, and the text metadata (permalink, full settings, software, GPU).
 */
import { version } from '../../package.json';
import type { Settings } from '../settings/Settings.ts';
import { leftMode } from '../settings/compareSides.ts';
import { modeInfo } from '../settings/modes.ts';
import type { PngText } from './pngText.ts';
import { METHOD_FIGURE_MODELS, METHOD_FIGURE_MODES } from './figureLayout.ts';

export const APP_NAME = 'Geometry-based shading';
export const SOFTWARE = `${APP_NAME} ${version} (WebGL2 implementation of Al-Rousan, Sunar & Kolivand 2017)`;

/** File names stay below this many characters (common file systems allow 255 bytes). */
export const MAX_FILE_NAME_LENGTH = 120;

export type ExportKind = 'view' | 'figure' | 'methods-figure';

/** A number in a file name: 4 significant digits, '.' as 'p' and '-' as 'm' (0.08 -> 0p08). */
function nameNumber(value: number): string {
  return String(Number(value.toPrecision(4)))
    .replace(/\./g, 'p')
    .replace(/-/g, 'm');
}

/** Lower case letters, digits and single hyphens only: safe on every file system and in any URL or shell. */
function safePart(text: string, maxLength: number): string {
  const safe = text
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '');
  return safe.slice(0, maxLength).replace(/-+$/, '') || 'model';
}

const LAYOUT_SHORT: Record<Exclude<Settings['compare'], 'off'>, string> = { split: 'split', 'side-by-side': 'sbs', difference: 'diff' };

/**
 * e.g. gbs_enhanced-gooch_bumpy_s2-ds1p75-ls2-lc0p08-a2_2x.png: mode (or left-vs-right and the
 * layout when comparing, or "figure"), model, sigma, the detail floor detailSigma (ds0 without
 * one), lambdaSharp, lambdaCurv, alpha, scale.
 * `modelName` is a loaded file's or URL's name, which the settings do not hold. A loaded
 * file's extension is dropped (bunny.obj -> bunny).
 */
export function exportFileName(settings: Settings, kind: ExportKind, scale: number, modelName: string | null = null): string {
  const view =
    kind === 'figure'
      ? 'figure'
      : kind === 'methods-figure'
        ? 'methods'
        : settings.compare === 'off'
          ? settings.mode
          : `${leftMode(settings)}-vs-${settings.mode}-${LAYOUT_SHORT[settings.compare]}`;
  const parameters = `s${nameNumber(settings.sigma)}-ds${nameNumber(settings.detailSigma)}-ls${nameNumber(settings.lambdaSharp)}-lc${nameNumber(settings.lambdaCurv)}-a${nameNumber(settings.alpha)}`;
  const suffix = `_${parameters}_${nameNumber(scale)}x.png`;
  const prefix = `gbs_${view}_`;
  const room = Math.max(8, MAX_FILE_NAME_LENGTH - prefix.length - suffix.length);
  const builtin = kind === 'methods-figure' ? METHOD_FIGURE_MODELS.join('-') : settings.model;
  const model = modelName === null ? builtin : modelName.replace(/\.[a-z0-9]{1,5}$/i, '');
  return `${prefix}${safePart(model, room)}${suffix}`;
}

export function modelLabel(settings: Settings, modelName: string | null): string {
  return modelName ?? settings.model;
}

/** "Enhanced Gooch on bumpy", "Gooch | Enhanced Gooch (split view) on bumpy", or the figure's title. */
export function exportTitle(settings: Settings, kind: ExportKind, modelName: string | null): string {
  const model = modelLabel(settings, modelName);
  if (kind === 'figure') return `Blinn-Phong, toon and Gooch shading, plain and enhanced, on ${model}`;
  if (kind === 'methods-figure')
    return `Shape-depiction methods compared (${METHOD_FIGURE_MODES.map((mode) => modeInfo(mode).label).join(', ')}) on ${modelName ?? METHOD_FIGURE_MODELS.join(', ')}`;
  if (settings.compare === 'off') return `${modeInfo(settings.mode).label} on ${model}`;
  const left = modeInfo(leftMode(settings)).label;
  const right = modeInfo(settings.mode).label;
  if (settings.compare === 'difference') return `Difference ${right} − ${left} (luminance × ${settings.differenceGain}) on ${model}`;
  const layout = settings.compare === 'split' ? 'split view' : 'side by side';
  return `${left} | ${right} (${layout}) on ${model}`;
}

/** The key parameters in the paper's symbols: the figure's caption and the PNG's Description. */
export function parameterCaption(settings: Settings, modelName: string | null): string {
  const g = settings.reflectanceScaling === 'all-styles' ? 'G in all styles' : 'G in Blinn-Phong only';
  return [
    modelLabel(settings, modelName),
    `σ = ${settings.sigma} %`,
    `σ0 = ${settings.detailSigma} %`,
    `λ_sharp = ${settings.lambdaSharp}`,
    `λ_curv = ${settings.lambdaCurv}`,
    `α = ${settings.alpha}`,
    `curvature: ${settings.curvatureMethod}`,
    g,
    `light ${settings.lightAzimuth}°, ${settings.lightElevation}°${settings.lightFollowsCamera ? ' (view)' : ''}`,
  ].join(' · ');
}

export interface ExportFacts {
  settings: Settings;
  kind: ExportKind;
  /** A loaded file's or URL's name; null for a built-in model. */
  modelName: string | null;
  /** Whether the permalink can load that model again (a URL can, a file from disk cannot). */
  modelInLink: boolean;
  /** The address-bar query of this state (v= included) and the absolute link with it. */
  query: string;
  link: string;
  size: { width: number; height: number };
  renderer: string;
  created: Date;
}

/**
 * The PNG's text chunks. `Permalink query` is the query the address bar holds for this
 * state; `Settings` is every setting as JSON, exact to the bit. Keywords Title, Software,
 * Description and Creation Time are PNG's registered ones.
 */
export function exportTextEntries(facts: ExportFacts): PngText[] {
  const { settings, kind, modelName, query, link, size } = facts;
  const entries: PngText[] = [
    { keyword: 'Title', text: exportTitle(settings, kind, modelName) },
    { keyword: 'Software', text: SOFTWARE },
    { keyword: 'Renderer', text: facts.renderer },
    { keyword: 'Creation Time', text: facts.created.toISOString() },
    { keyword: 'Description', text: `${parameterCaption(settings, modelName)} · ${size.width} × ${size.height} px` },
    { keyword: 'Permalink query', text: query },
    { keyword: 'Permalink', text: link },
    { keyword: 'Settings', text: JSON.stringify(settings) },
  ];
  if (modelName !== null) {
    entries.push({
      keyword: 'Model',
      text: facts.modelInLink
        ? `${modelName} (its URL is in the permalink)`
        : `${modelName} (a local file: the permalink does not carry it; load it again)`,
    });
  }
  return entries;
}
