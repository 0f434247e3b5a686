/**
 * PNG exports of the view and of the figure grids, with the state in their text metadata
 * and file name. A figure's cells are requests: each is the view drawn with the cell's mode
 * (captureImage with a patch), and the app's settings never change. A cell on another
 * built-in model (the methods figure's rows) is drawn by a viewer of its own, made for the
 * figure and disposed after it. All cells share the view's camera and light.
 */
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { Settings } from '../settings/Settings.ts';
import { EXPORT_SCALES, MAX_EXPORT_PIXELS, isExportScale, reductionNotice, type CapturedImage, type Size } from './captureSize.ts';
import { exportFileName, exportTextEntries, parameterCaption, type ExportKind } from './exportDescription.ts';
import {
  METHOD_FIGURE_MODELS,
  figureCellScale,
  figureGrid,
  figureLayout,
  type FigureCell,
  type FigureKind,
  type FigureLayout,
} from './figureLayout.ts';
import { insertTextChunks } from './pngText.ts';

export type ExportSource = Pick<ShadingApp, 'get' | 'captureImage' | 'canvasSize' | 'rendererName'>;

/** A viewer of another built-in model for a figure's rows, with the view's settings otherwise. */
export interface FigureViewer {
  captureImage(scale: number, patch: Partial<Settings>): Promise<CapturedImage>;
  dispose(): void;
}

export interface ExportContext {
  /** The query the address bar holds for these settings. */
  permalinkQuery(settings: Settings): string;
  /** The absolute link for such a query. */
  link(query: string): string;
  /** The name of a loaded file or URL model, or null for a built-in one. */
  modelName(): string | null;
  /** Whether the permalink loads that model again (it has its URL). */
  modelInLink(): boolean;
  notice(text: string): void;
  progress(label: string, fraction: number | null): void;
  /** A viewer of these settings (another built-in model) at the canvas's size, ready to draw. */
  figureViewer(settings: Settings): Promise<FigureViewer>;
}

export interface ExportResult {
  fileName: string;
  blob: Blob;
  width: number;
  height: number;
  requested: Size;
  /** Why the size was reduced, or null. */
  limitedBy: string | null;
  /** The state the picture shows. */
  settings: Settings;
  /** Figures only: where each mode's picture is. */
  cells?: FigureCell[];
}

export class Exporter {
  private running = false;

  constructor(
    private readonly source: ExportSource,
    private readonly context: ExportContext,
  ) {}

  /** What the canvas shows, at scale x its CSS size. */
  png(scale: number): Promise<ExportResult> {
    return this.exclusive(scale, async () => {
      const capture = await this.source.captureImage(scale);
      const settings = this.source.get();
      const notice = reductionNotice('The image was', capture);
      if (notice) this.context.notice(notice);
      return this.encode(capture.canvas, settings, 'view', givenScale(capture, scale), capture);
    });
  }

  /**
   * 'styles': Blinn-Phong, toon and Gooch (rows) x plain and enhanced (columns). 'methods': plain,
   * enhanced Blinn-Phong and the peer methods (columns) x three built-in models (rows), or the
   * loaded file alone. One capture each.
   */
  figure(scale: number, kind: FigureKind = 'styles'): Promise<ExportResult> {
    return this.exclusive(scale, async () => {
      const saved = this.source.get();
      const savedName = this.context.modelName();
      const grid = figureGrid(kind, savedName !== null);
      const contents = grid.flat();
      const base = this.source.canvasSize();
      const cellScale = figureCellScale(base, scale, MAX_EXPORT_PIXELS, grid);
      const captures: CapturedImage[] = [];
      // the view's camera and parameters for every cell, as they were when the export began
      const viewers = new Map<string, Promise<FigureViewer>>();
      try {
        for (const { mode, model, label } of contents) {
          this.context.progress(`Figure: ${label}`, captures.length / contents.length);
          const patch = { mode, compare: 'off' as const };
          // the cells draw the view's mesh data: a new model or sigma meanwhile would mix two states
          const now = this.source.get();
          if (now.model !== saved.model || now.sigma !== saved.sigma || this.context.modelName() !== savedName)
            throw new Error('the model or its smoothing changed while the figure was being drawn; try again');
          if (model === undefined || (model === saved.model && savedName === null)) {
            captures.push(await this.source.captureImage(cellScale, { ...saved, ...patch }));
            continue;
          }
          if (!viewers.has(model)) viewers.set(model, this.context.figureViewer({ ...saved, ...patch, model }));
          captures.push(await (await viewers.get(model)!).captureImage(cellScale, patch));
        }
      } finally {
        for (const viewer of viewers.values())
          void viewer.then(
            (v) => v.dispose(),
            () => undefined,
          );
        this.context.progress('', null);
      }
      const cell = captures[0];
      const layout = figureLayout(cell.width, cell.height, grid);
      const asked = figureLayout(Math.round(base.width * scale), Math.round(base.height * scale), grid);
      const limitedBy =
        cell.limitedBy ?? (cellScale < scale ? `the export budget of ${(MAX_EXPORT_PIXELS / 1e6).toFixed(1)} megapixels` : null);
      const size = { width: layout.width, height: layout.height, requested: { width: asked.width, height: asked.height }, limitedBy };
      const notice = reductionNotice('The figure was', size);
      if (notice) this.context.notice(notice);
      const canvas = drawFigure(
        layout,
        captures,
        parameterCaption(
          saved,
          kind === 'methods' && this.context.modelName() === null ? METHOD_FIGURE_MODELS.join(', ') : this.context.modelName(),
        ),
      );
      const result = await this.encode(canvas, saved, kind === 'styles' ? 'figure' : 'methods-figure', givenScale(cell, scale), size);
      return { ...result, cells: layout.cells };
    });
  }

  private async encode(
    canvas: HTMLCanvasElement,
    settings: Settings,
    kind: ExportKind,
    scale: number,
    size: { requested: Size; limitedBy: string | null },
  ): Promise<ExportResult> {
    const encoded = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
    if (!encoded) throw new Error(`this browser could not encode a ${canvas.width} × ${canvas.height} PNG`);
    const query = this.context.permalinkQuery(settings);
    const modelName = this.context.modelName();
    const entries = exportTextEntries({
      settings,
      kind,
      modelName,
      modelInLink: this.context.modelInLink(),
      query,
      link: this.context.link(query),
      size: canvas,
      renderer: this.source.rendererName(),
      created: new Date(),
    });
    const bytes = insertTextChunks(new Uint8Array(await encoded.arrayBuffer()), entries);
    return {
      fileName: exportFileName(settings, kind, scale, modelName),
      blob: new Blob([bytes], { type: 'image/png' }),
      width: canvas.width,
      height: canvas.height,
      requested: size.requested,
      limitedBy: size.limitedBy,
      settings,
    };
  }

  private async exclusive(scale: number, work: () => Promise<ExportResult>): Promise<ExportResult> {
    if (!isExportScale(scale)) throw new Error(`the export scale must be ${EXPORT_SCALES.join(', ')}; got ${JSON.stringify(scale)}`);
    if (this.running) throw new Error('an export is already running; wait for it to finish');
    this.running = true;
    try {
      return await work();
    } finally {
      this.running = false;
    }
  }
}

/** White page, each capture copied 1:1 into its cell, its label above it, the caption below the grid. */
function drawFigure(layout: FigureLayout, captures: CapturedImage[], caption: string): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.width = layout.width;
  canvas.height = layout.height;
  const g = canvas.getContext('2d');
  if (!g) throw new Error('this browser could not create a 2D canvas for the figure');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, layout.width, layout.height);
  g.fillStyle = '#111111';
  g.font = `${layout.fontPx}px system-ui, sans-serif`;
  layout.cells.forEach((cell, i) => {
    // same size as the capture, so the copy is exact (no resampling)
    g.drawImage(captures[i].canvas, cell.x, cell.y);
    g.fillText(cell.label, cell.labelX, cell.labelY, cell.width);
  });
  g.fillText(caption, layout.captionX, layout.captionY, layout.captionWidth);
  return canvas;
}

/** The scale the image has: the one asked for, or two decimals of the reduced one (for the file name). */
function givenScale(capture: CapturedImage, asked: number): number {
  return capture.width === Math.round(capture.base.width * asked) ? asked : Math.round((100 * capture.width) / capture.base.width) / 100;
}
