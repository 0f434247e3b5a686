/**
 * Links of the v=1 format gave sigma and exaggerated shading's sigma_0 in mean edge lengths
 * of their mesh; they are now per cent of the model radius (issue 24). The viewer converts
 * such a link's widths once the link's model is shown, with that mesh's mean edge length and
 * radius, so that an old link opens with the picture it had. A chunk of its own: only old
 * links load it. Such a link also opens without the detail floor it did not have, and a
 * link that left sigma out gets the v=1 default (2 edge lengths), converted.
 */
import type { Settings, SideOverrides } from '../settings/Settings.ts';
import { describeValue, type Warn } from '../settings/validateSettings.ts';
import { isLegacyQuery, LEFT_PREFIX, LEGACY_WIDTH_KEYS, modelUrlFromQuery } from '../settings/urlState.ts';
import type { ModelInfo } from './MeshResources.ts';

type LegacyWidthKey = (typeof LEGACY_WIDTH_KEYS)[number];

/** A v=1 link's widths in mean edge lengths, the left side's under `left`. */
export interface LegacyWidths {
  right: Partial<Record<LegacyWidthKey, number>>;
  left: Partial<Record<LegacyWidthKey, number>>;
  /** v=1 had no detail floor: its pictures are those of detailSigma 0, unless the link names one. */
  detailFloorNamed: boolean;
}

/**
 * The v=1 default of sigma, in mean edge lengths: a link that did not name sigma drew with
 * it, so it is converted like a named one (today's default is another width, with a floor).
 */
const LEGACY_DEFAULT_SIGMA = 2;

/** Their old ranges (edge lengths), within which v=1 accepted them. */
const LEGACY_RANGES: Record<LegacyWidthKey, number> = { sigma: 8, exaggeratedSigma0: 4 };

/** The widths a link of an older format names, in mean edge lengths (a bad one is warned about and left out). */
export function legacyWidthsFromQuery(search: string, warn: Warn): LegacyWidths {
  const params = new URLSearchParams(search);
  const widths: LegacyWidths = { right: {}, left: {}, detailFloorNamed: params.has('detailSigma') };
  if (!isLegacyQuery(search)) return widths;
  for (const key of LEGACY_WIDTH_KEYS) {
    for (const [side, name] of [
      ['right', key],
      ['left', `${LEFT_PREFIX}${key}`],
    ] as const) {
      const raw = params.get(name);
      if (raw === null) continue;
      const value = Number(raw);
      if (raw.trim() !== '' && Number.isFinite(value) && value >= 0 && value <= LEGACY_RANGES[key]) widths[side][key] = value;
      else warn(`${name}=${describeValue(raw)} of a v=1 link must be a number of edge lengths in [0, ${LEGACY_RANGES[key]}]; ignored`);
    }
  }
  widths.right.sigma ??= LEGACY_DEFAULT_SIGMA;
  return widths;
}

/** Whether a link of an older format has widths to convert (the conversion then rewrites the address): every v=1 link has sigma. */
export function namesLegacyWidths(search: string): boolean {
  const { right, left } = legacyWidthsFromQuery(search, () => undefined);
  return Object.keys(right).length + Object.keys(left).length > 0;
}

/** The widths of a v=1 link as a settings patch for a mesh of this mean edge length and radius. */
export function legacyWidthPatch(widths: LegacyWidths, meanEdgeLength: number, radius: number): Partial<Settings> {
  const percentPerEdgeLength = radius > 0 ? (100 * meanEdgeLength) / radius : 0;
  const convert = (value: number) => Number((value * percentPerEdgeLength).toPrecision(4));
  const patch: Partial<Settings> = {};
  const left: SideOverrides = {};
  for (const [key, value] of Object.entries(widths.right)) patch[key as LegacyWidthKey] = convert(value);
  for (const [key, value] of Object.entries(widths.left)) left[key as LegacyWidthKey] = convert(value);
  if (Object.keys(left).length > 0) patch.left = left;
  if (!widths.detailFloorNamed) patch.detailSigma = 0;
  return patch;
}

/** One v=1 link's conversion: waits for its model (built in, or the file or URL it names). */
export class LegacyLinkConversion {
  private widths: LegacyWidths | null;
  /** The link names a model to download (`?model=<url>`): the built-in model shown first is not its. */
  private readonly linkLoadsModel: boolean;

  constructor(search: string, warn: Warn) {
    this.widths = legacyWidthsFromQuery(search, warn);
    this.linkLoadsModel = modelUrlFromQuery(search) !== null;
  }

  /** The patch for the mesh just shown, once; null when there is none or the link's model is not shown yet. */
  patchFor(info: ModelInfo | null, builtinShown: boolean): Partial<Settings> | null {
    if (!this.widths || !info || builtinShown === this.linkLoadsModel) return null;
    const patch = legacyWidthPatch(this.widths, info.meanEdgeLength, info.radius);
    this.widths = null;
    return patch;
  }
}
