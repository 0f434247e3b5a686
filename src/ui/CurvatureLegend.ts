/**
 * The diverging map's legend: the curvature views' range in the app's units, or the
 * difference view's luminance difference.
 */
import { DIVERGING_COLORMAP } from '../render/divergingColormap.ts';
import { sideSettings } from '../settings/compareSides.ts';
import type { Settings } from '../settings/Settings.ts';
import { modeInfo, styleOf } from '../settings/modes.ts';

export class CurvatureLegend {
  readonly element = document.createElement('figure');
  private readonly title = document.createElement('figcaption');
  private readonly minLabel = document.createElement('span');
  private readonly zeroLabel = document.createElement('span');
  private readonly maxLabel = document.createElement('span');

  constructor(parent: HTMLElement) {
    this.element.className = 'curvature-legend';
    this.element.setAttribute('aria-label', 'curvature colour legend');
    const bar = document.createElement('div');
    bar.className = 'curvature-legend__bar';
    const stops = DIVERGING_COLORMAP.map(
      ([r, g, b], i) =>
        `rgb(${Math.round(r * 255)} ${Math.round(g * 255)} ${Math.round(b * 255)}) ${(100 * i) / (DIVERGING_COLORMAP.length - 1)}%`,
    );
    bar.style.background = `linear-gradient(to right, ${stops.join(', ')})`;
    const labels = document.createElement('div');
    labels.className = 'curvature-legend__labels';
    labels.append(this.minLabel, this.zeroLabel, this.maxLabel);
    this.element.append(this.title, bar, labels);
    parent.append(this.element);
  }

  update(settings: Settings): void {
    if (settings.compare === 'difference') {
      const reach = format(1 / settings.differenceGain);
      this.element.hidden = false;
      this.title.textContent = `luminance difference, right − left (× ${settings.differenceGain})`;
      this.minLabel.textContent = `−${reach} right darker`;
      this.zeroLabel.textContent = '0';
      this.maxLabel.textContent = `right brighter +${reach}`;
      return;
    }
    // each side that shows curvature, with its own mode, estimator and range
    const sides: [string, Settings][] =
      settings.compare === 'off'
        ? [['', settings]]
        : [
            ['left: ', sideSettings(settings, 'left')],
            ['right: ', settings],
          ];
    const shown = sides.filter(([, side]) => styleOf(side.mode).showsCurvature === true);
    this.element.hidden = shown.length === 0;
    if (shown.length === 0) return;
    const titles = shown.map(([, side]) => curvatureTitle(side));
    const ranges = shown.map(([, side]) => format(side.curvatureRange));
    const same = (values: string[]) => values.every((v) => v === values[0]);
    const named = (values: string[]) => (same(values) ? values[0] : values.map((v, i) => `${shown[i][0]}${v}`).join('; '));
    this.title.textContent = shown.length === 1 && settings.compare !== 'off' ? `${shown[0][0]}${titles[0]}` : named(titles);
    const range = same(ranges) ? ranges[0] : ranges.join(' / ');
    this.minLabel.textContent = `−${range} concave`;
    this.zeroLabel.textContent = '0';
    this.maxLabel.textContent = `convex +${range}`;
  }
}

function curvatureTitle(settings: Settings): string {
  const normal = modeInfo(settings.mode).enhanced ? "of n'" : 'of n';
  if (settings.curvatureMethod === 'seed') return `seed heuristic curvature ${normal} (screen-dependent, clamped to ±1)`;
  return `mean curvature × model radius ${normal} — ${ESTIMATOR_NAMES[settings.curvatureMethod]}`;
}

const ESTIMATOR_NAMES: Record<Settings['curvatureMethod'], string> = {
  'shape-operator': 'shape operator (dFdx/dFdy)',
  hessian: 'Hessian of depth (Sobel, 2 passes)',
  vertex: 'vertex tensors of n and n_s (Rusinkiewicz)',
  'vertex-exact': 'vertex tensor of the sharpened vertex normals',
  seed: 'seed heuristic',
};

function format(value: number): string {
  return Number(value.toPrecision(3)).toString();
}
