/**
 * The comparison's labels and, in the split view, its draggable divider. Dragging writes
 * `splitPosition`; everything else follows the settings. Text only, never markup.
 */
import { SETTINGS_SCHEMA, SIDE_PARAMETER_KEYS, type Settings } from '../settings/Settings.ts';
import { modeInfo } from '../settings/modes.ts';
import { leftMode } from '../settings/compareSides.ts';

export class CompareOverlay {
  private readonly leftLabel = document.createElement('div');
  private readonly rightLabel = document.createElement('div');
  private readonly divider = document.createElement('div');

  constructor(
    parent: HTMLElement,
    private readonly onDrag: (splitPosition: number) => void,
  ) {
    this.leftLabel.className = 'compare-label compare-label--left';
    this.rightLabel.className = 'compare-label compare-label--right';
    this.divider.className = 'compare-divider';
    this.divider.setAttribute('role', 'separator');
    // a focusable separator is a widget: it states where it is (per cent from the left)
    this.divider.setAttribute('aria-label', 'divider between the two sides; left and right arrows move it');
    this.divider.setAttribute('aria-orientation', 'vertical');
    this.divider.setAttribute('aria-valuemin', '5');
    this.divider.setAttribute('aria-valuemax', '95');
    this.divider.setAttribute('aria-valuenow', '50');
    this.divider.tabIndex = 0;
    parent.append(this.leftLabel, this.rightLabel, this.divider);
    this.divider.addEventListener('pointerdown', (event) => {
      this.divider.setPointerCapture(event.pointerId);
      event.preventDefault();
    });
    this.divider.addEventListener('pointermove', (event) => {
      if (!this.divider.hasPointerCapture(event.pointerId)) return;
      const bounds = parent.getBoundingClientRect();
      this.onDrag((event.clientX - bounds.left) / bounds.width);
    });
    this.divider.addEventListener('keydown', (event) => {
      const step = event.key === 'ArrowLeft' ? -0.02 : event.key === 'ArrowRight' ? 0.02 : 0;
      if (!step) return;
      event.preventDefault();
      this.onDrag(this.position + step);
    });
    this.update(null);
  }

  private position = 0.5;

  update(settings: Settings | null): void {
    const layout = settings?.compare ?? 'off';
    const visible = layout !== 'off';
    this.leftLabel.hidden = this.rightLabel.hidden = !visible;
    this.divider.hidden = layout !== 'split';
    if (!settings || !visible) return;
    const left = `${modeInfo(leftMode(settings)).label}${ownParameters(settings)}`;
    const right = modeInfo(settings.mode).label;
    if (layout === 'difference') {
      this.leftLabel.hidden = true;
      this.rightLabel.textContent = `${right} − ${left}: luminance × ${settings.differenceGain}`;
      this.rightLabel.style.left = '50%';
      this.rightLabel.classList.add('compare-label--centred');
      return;
    }
    this.rightLabel.classList.remove('compare-label--centred');
    this.leftLabel.textContent = left;
    this.rightLabel.textContent = right;
    this.position = layout === 'split' ? settings.splitPosition : 0.5;
    const percent = `${(100 * this.position).toFixed(2)}%`;
    this.divider.style.left = percent;
    this.divider.setAttribute('aria-valuenow', String(Math.round(100 * this.position)));
    this.leftLabel.style.right = `calc(100% - ${percent} + 8px)`;
    this.rightLabel.style.left = `calc(${percent} + 8px)`;
  }
}

/** The left side's own values that differ from the right side's, e.g. " (lambda sharpen 0, sigma 4)". */
function ownParameters(settings: Settings): string {
  const own = SIDE_PARAMETER_KEYS.filter((key) => settings.left[key] !== undefined && settings.left[key] !== settings[key]);
  if (own.length === 0) return '';
  const shown = own.slice(0, 3).map((key) => `${SETTINGS_SCHEMA[key].label.replace(/ \(.*\)$/, '')} ${String(settings.left[key])}`);
  return ` (${shown.join(', ')}${own.length > 3 ? ', …' : ''})`;
}
