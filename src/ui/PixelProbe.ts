/**
 * The pixel probe: a click on the canvas (without dragging, which orbits) shows n, n_s,
 * n', curvature, delta, P and G at that pixel, with a marker. Escape or × closes it.
 * Text only, never markup.
 */
import type { ProbeReading } from '../app/ShadingApp.ts';
import type { Settings } from '../settings/Settings.ts';
import { probeLines } from './probeText.ts';

/** A press that moves less than this (CSS px) is a click, not an orbit. */
const CLICK_SLOP = 4;

export class PixelProbe {
  readonly element = document.createElement('section');
  private readonly list = document.createElement('dl');
  private readonly marker = document.createElement('div');
  private pressed: { x: number; y: number; id: number } | null = null;
  private request = 0;

  constructor(
    parent: HTMLElement,
    private readonly canvas: HTMLCanvasElement,
    private readonly read: (x: number, y: number) => Promise<ProbeReading | null>,
    private readonly settings: () => Settings,
  ) {
    this.element.className = 'pixel-probe';
    this.element.setAttribute('aria-label', 'pixel probe');
    this.element.hidden = true;
    const title = document.createElement('h2');
    title.textContent = 'Pixel probe';
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = '×';
    close.setAttribute('aria-label', 'close the pixel probe');
    close.addEventListener('click', () => this.hide());
    title.append(close);
    this.element.append(title, this.list);
    this.marker.className = 'pixel-probe__marker';
    this.marker.hidden = true;
    parent.append(this.element, this.marker);

    canvas.addEventListener('pointerdown', (event) => {
      if (event.isPrimary && event.button === 0) this.pressed = { x: event.clientX, y: event.clientY, id: event.pointerId };
    });
    canvas.addEventListener('pointerup', (event) => {
      const press = this.pressed;
      this.pressed = null;
      if (!press || press.id !== event.pointerId) return;
      if (Math.hypot(event.clientX - press.x, event.clientY - press.y) > CLICK_SLOP) return;
      const bounds = canvas.getBoundingClientRect();
      void this.probeAt(event.clientX - bounds.left, event.clientY - bounds.top);
    });
    window.addEventListener('keydown', (event) => {
      if (event.key === 'Escape') this.hide();
    });
  }

  /** Probes the canvas point (CSS px from its top left) and shows the reading. */
  async probeAt(x: number, y: number): Promise<ProbeReading | null> {
    const request = ++this.request;
    const reading = await this.read(x, y);
    if (request !== this.request) return reading; // a newer click won
    if (!reading) {
      this.hide();
      return null;
    }
    this.show(reading, x, y);
    return reading;
  }

  hide(): void {
    this.request++;
    this.element.hidden = true;
    this.marker.hidden = true;
  }

  private show(reading: ProbeReading, x: number, y: number): void {
    const rows = probeLines(reading, this.settings()).flatMap(({ label, value }) => {
      const term = document.createElement('dt');
      term.textContent = label;
      const description = document.createElement('dd');
      description.textContent = value;
      return [term, description];
    });
    this.list.replaceChildren(...rows);
    this.element.hidden = false;
    const canvasBounds = this.canvas.getBoundingClientRect();
    const parentBounds = (this.marker.offsetParent ?? document.body).getBoundingClientRect();
    this.marker.style.left = `${canvasBounds.left - parentBounds.left + x}px`;
    this.marker.style.top = `${canvasBounds.top - parentBounds.top + y}px`;
    this.marker.hidden = false;
  }
}
