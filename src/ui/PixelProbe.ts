/**
 * The pixel probe: a click on the canvas (without dragging, which orbits) shows n, n_s,
 * n', curvature, delta, P and G at that pixel, with a marker. Escape or × closes it.
 * Text only, never markup. While a reading is on its way the panel has data-reading="pending".
 */
import type { ProbeReading } from '../app/probeReading.ts';
import type { Settings } from '../settings/Settings.ts';
import { probeLines } from './probeText.ts';
import { closeButton } from './closeButton.ts';
import type { Sheet } from './narrowScreen.ts';

/** A press that moves less than this (CSS px) is a click, not an orbit. */
const CLICK_SLOP = 4;
/** After a change, the open probe reads its pixel again once changes pause this long (an orbit sends many). */
const REFRESH_DELAY_MS = 150;

export class PixelProbe implements Sheet {
  readonly element = document.createElement('section');
  private readonly list = document.createElement('dl');
  private readonly marker = document.createElement('div');
  private pressed: { x: number; y: number; id: number } | null = null;
  private request = 0;
  private probed: { x: number; y: number } | null = null;
  /** The point of the reading on its way, if any. */
  private aim: { x: number; y: number } | null = null;
  private refreshTimer: ReturnType<typeof setTimeout> | undefined;
  private readonly openListeners: (() => void)[] = [];

  constructor(
    parent: HTMLElement,
    private readonly canvas: HTMLCanvasElement,
    private readonly read: (x: number, y: number) => Promise<ProbeReading | null>,
    private readonly settings: () => Settings,
    /** Where the readings go (the overlays' left stack); the marker stays over the canvas in `parent`. */
    panelParent: HTMLElement = parent,
  ) {
    this.element.className = 'pixel-probe';
    this.element.setAttribute('aria-label', 'pixel probe');
    this.element.hidden = true;
    const title = document.createElement('h2');
    title.textContent = 'Pixel probe';
    title.append(closeButton('close the pixel probe', () => this.hide()));
    this.element.append(title, this.list);
    this.marker.className = 'pixel-probe__marker';
    this.marker.hidden = true;
    panelParent.append(this.element);
    parent.append(this.marker);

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
    this.aim = { x, y };
    this.element.dataset.reading = 'pending';
    let reading: ProbeReading | null;
    try {
      reading = await this.read(x, y);
    } finally {
      if (request === this.request) {
        delete this.element.dataset.reading;
        this.aim = null;
      }
    }
    if (request !== this.request) return reading; // a newer click won
    if (!reading) {
      this.hide();
      return null;
    }
    this.show(reading, x, y);
    return reading;
  }

  /** The keyboard's probe: opens at the canvas centre, or reads again where it is. */
  place(): void {
    const point = this.element.hidden ? null : this.probed;
    void this.probeAt(point?.x ?? this.canvas.clientWidth / 2, point?.y ?? this.canvas.clientHeight / 2);
  }

  /** Moves the probe by (dx, dy) CSS px, inside the canvas; from the centre when it is closed. */
  moveBy(dx: number, dy: number): void {
    // from the point asked for last: key repeats come faster than the readings
    const from = this.aim ??
      (this.element.hidden ? null : this.probed) ?? { x: this.canvas.clientWidth / 2, y: this.canvas.clientHeight / 2 };
    const x = Math.min(this.canvas.clientWidth - 1, Math.max(0, from.x + dx));
    const y = Math.min(this.canvas.clientHeight - 1, Math.max(0, from.y + dy));
    void this.probeAt(x, y);
  }

  /** The settings or the view changed: an open probe reads its pixel again, so it never shows a stale mode. */
  refresh(): void {
    clearTimeout(this.refreshTimer);
    const point = this.probed;
    if (this.element.hidden || !point) return;
    // marked at once, so that a test (or a user script) can wait until the refresh is done
    this.element.dataset.reading = 'pending';
    this.refreshTimer = setTimeout(() => void this.probeAt(point.x, point.y), REFRESH_DELAY_MS);
  }

  onOpen(listener: () => void): void {
    this.openListeners.push(listener);
  }

  close(): void {
    this.hide();
  }

  hide(): void {
    this.request++;
    this.probed = null;
    this.aim = null;
    clearTimeout(this.refreshTimer);
    delete this.element.dataset.reading;
    this.element.hidden = true;
    this.marker.hidden = true;
  }

  private show(reading: ProbeReading, x: number, y: number): void {
    this.probed = { x, y };
    const rows = probeLines(reading, this.settings()).flatMap(({ label, value }) => {
      const term = document.createElement('dt');
      term.textContent = label;
      const description = document.createElement('dd');
      description.textContent = value;
      return [term, description];
    });
    this.list.replaceChildren(...rows);
    const opening = this.element.hidden;
    this.element.hidden = false;
    if (opening) for (const listener of this.openListeners) listener();
    const canvasBounds = this.canvas.getBoundingClientRect();
    const parentBounds = (this.marker.offsetParent ?? document.body).getBoundingClientRect();
    this.marker.style.left = `${canvasBounds.left - parentBounds.left + x}px`;
    this.marker.style.top = `${canvasBounds.top - parentBounds.top + y}px`;
    this.marker.hidden = false;
  }
}
