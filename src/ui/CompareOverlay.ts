/**
 * The comparison's labels and, in the split view, its draggable divider. Dragging writes
 * `splitPosition`; everything else follows the settings. Text only, never markup.
 */
import type { Settings } from '../settings/Settings.ts';
import { modeInfo, plainCounterpart } from '../settings/modes.ts';

export class CompareOverlay {
  private readonly leftLabel = document.createElement('div');
  private readonly rightLabel = document.createElement('div');
  private readonly divider = document.createElement('div');

  constructor(parent: HTMLElement, private readonly onDrag: (splitPosition: number) => void) {
    this.leftLabel.className = 'compare-label compare-label--left';
    this.rightLabel.className = 'compare-label compare-label--right';
    this.divider.className = 'compare-divider';
    this.divider.setAttribute('role', 'separator');
    this.divider.setAttribute('aria-label', 'drag to move the divider');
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
      if (step) this.onDrag(this.position + step);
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
    const left = settings.compareLeftMode === 'auto' ? plainCounterpart(settings.mode) : settings.compareLeftMode;
    this.leftLabel.textContent = modeInfo(left).label;
    this.rightLabel.textContent = modeInfo(settings.mode).label;
    this.position = layout === 'split' ? settings.splitPosition : 0.5;
    const percent = `${(100 * this.position).toFixed(2)}%`;
    this.divider.style.left = percent;
    this.leftLabel.style.right = `calc(100% - ${percent} + 8px)`;
    this.rightLabel.style.left = `calc(${percent} + 8px)`;
  }
}
