/**
 * The overlays' shared places: the left stack (equations, pixel probe) and the bottom bar
 * (legend, model status). The comparison labels' height and the bottom bar's top are
 * measured here and handed to style.css as --labels and --bottom-reserve, so that the
 * bottom bar sits above the labels and the stack and the panel end above the bar, however
 * the texts wrap on a narrow screen.
 */
export class OverlayLayout {
  readonly stack = document.createElement('div');
  readonly bottom = document.createElement('div');
  private readonly observer = new ResizeObserver(() => this.refresh());
  private readonly labels: HTMLElement[] = [];

  constructor(private readonly root: HTMLElement) {
    this.stack.className = 'overlay-stack';
    this.bottom.className = 'overlay-bottom';
    root.append(this.stack, this.bottom);
    this.observer.observe(root);
    this.observer.observe(this.bottom);
  }

  /** The bottom row's labels (the comparison's): the bottom bar goes above the tallest shown. */
  watchLabels(labels: HTMLElement[]): void {
    for (const label of labels) {
      this.labels.push(label);
      this.observer.observe(label);
    }
    this.refresh();
  }

  refresh(): void {
    const rootBox = this.root.getBoundingClientRect();
    const gap = this.bottom.getBoundingClientRect().left - rootBox.left;
    const labelHeight = Math.max(0, ...this.labels.filter((label) => !label.hidden).map((label) => label.getBoundingClientRect().height));
    const style = document.documentElement.style;
    style.setProperty('--labels', labelHeight > 0 ? `${Math.ceil(labelHeight + gap / 2)}px` : '0px');
    // the panel lives outside #app (lil-gui places itself in <body>): hence the root element
    const reserve = rootBox.bottom - this.bottom.getBoundingClientRect().top + gap;
    style.setProperty('--bottom-reserve', `${Math.ceil(reserve)}px`);
  }
}
