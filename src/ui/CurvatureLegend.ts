/**
 * The diverging map's legend: the curvature views' range in the app's units, or the
 * difference view's luminance difference.
 */
import { DIVERGING_COLORMAP } from '../render/divergingColormap.ts';
import type { Settings } from '../settings/Settings.ts';
import { modeInfo } from '../settings/modes.ts';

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
    const stops = DIVERGING_COLORMAP.map(([r, g, b], i) => `rgb(${Math.round(r * 255)} ${Math.round(g * 255)} ${Math.round(b * 255)}) ${(100 * i) / (DIVERGING_COLORMAP.length - 1)}%`);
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
    const visible = modeInfo(settings.mode).style === 'curvature-view';
    this.element.hidden = !visible;
    if (!visible) return;
    const range = settings.curvatureRange;
    const seed = settings.curvatureMethod === 'seed';
    const normal = modeInfo(settings.mode).enhanced ? "of n'" : 'of n';
    const estimator = ESTIMATOR_NAMES[settings.curvatureMethod];
    // The vertex tensor is of the mesh itself: sharpening does not enter it.
    const of = settings.curvatureMethod === 'vertex' ? 'of the mesh' : normal;
    this.title.textContent = seed
      ? `seed heuristic curvature ${normal} (screen-dependent, clamped to ±1)`
      : `mean curvature × model radius ${of} — ${estimator}`;
    this.minLabel.textContent = `−${format(range)} concave`;
    this.zeroLabel.textContent = '0';
    this.maxLabel.textContent = `convex +${format(range)}`;
  }
}

const ESTIMATOR_NAMES: Record<Settings['curvatureMethod'], string> = {
  'shape-operator': 'shape operator (dFdx/dFdy)',
  hessian: 'Hessian of depth (Sobel, 2 passes)',
  vertex: 'vertex tensor (Rusinkiewicz)',
  seed: 'seed heuristic',
};

function format(value: number): string {
  return Number(value.toPrecision(3)).toString();
}
