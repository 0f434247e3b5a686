/**
 * The figures' grids. 'styles', as in the paper's figures: rows = styles, columns = plain |
 * enhanced, on the shown model. 'methods': the paper's enhanced Blinn-Phong beside the peer
 * methods (columns) on three built-in models (rows), or on the loaded file alone. Each cell
 * has its label in a band above it (so the picture itself is untouched) and the figure ends
 * with a caption line. Pure geometry; Exporter draws it.
 */
import { COMPARED_METHODS, PAPER_STYLE_PAIRS } from '../settings/comparedModes.ts';
import { modeInfo, type ModeId } from '../settings/modes.ts';
import type { ModelId } from '../settings/Settings.ts';

export type FigureKind = 'styles' | 'methods';
export const FIGURE_KINDS: readonly FigureKind[] = ['styles', 'methods'];

/** The styles figure's rows: the paper's lit styles, plain | enhanced (src/settings/comparedModes.ts). */
export const FIGURE_ROWS: readonly (readonly [ModeId, ModeId])[] = PAPER_STYLE_PAIRS;

/** The methods figure's columns: plain, the paper's enhancement, then the peers of docs/methods-compared.md. */
export const METHOD_FIGURE_MODES: readonly ModeId[] = COMPARED_METHODS;
/** Its rows while a built-in model is shown: a scan, a bumpy blob, an analytic wave. */
export const METHOD_FIGURE_MODELS: readonly ModelId[] = ['bunny', 'bumpy', 'wave'];

/** What one cell shows: a mode, on a built-in model (absent: the model shown now). */
export interface FigureContent {
  mode: ModeId;
  model?: ModelId;
  label: string;
}

export type FigureGrid = readonly (readonly FigureContent[])[];

/** The grid of a figure kind; `fileShown`: a loaded file is the methods figure's only row. */
export function figureGrid(kind: FigureKind, fileShown = false): FigureGrid {
  if (kind === 'styles') return FIGURE_ROWS.map((modes) => modes.map((mode) => ({ mode, label: modeInfo(mode).label })));
  const models: readonly (ModelId | undefined)[] = fileShown ? [undefined] : METHOD_FIGURE_MODELS;
  return models.map((model) =>
    METHOD_FIGURE_MODES.map((mode) => ({ mode, model, label: model ? `${model}: ${modeInfo(mode).label}` : modeInfo(mode).label })),
  );
}

export interface FigureCell extends FigureContent {
  row: number;
  column: number;
  /** The picture's rectangle in the figure, top-left origin. */
  x: number;
  y: number;
  width: number;
  height: number;
  /** Baseline-left of the label. */
  labelX: number;
  labelY: number;
}

export interface FigureLayout {
  width: number;
  height: number;
  fontPx: number;
  cells: FigureCell[];
  captionX: number;
  captionY: number;
  /** Width the caption may take. */
  captionWidth: number;
}

export function figureLayout(cellWidth: number, cellHeight: number, grid: FigureGrid = figureGrid('styles')): FigureLayout {
  const fontPx = Math.max(12, Math.round(Math.min(cellHeight, cellWidth) / 28));
  const gap = Math.round(fontPx * 0.6);
  const band = Math.round(fontPx * 1.6);
  const cells: FigureCell[] = [];
  grid.forEach((contents, row) => {
    contents.forEach((content, column) => {
      const x = gap + column * (cellWidth + gap);
      const top = gap + row * (band + cellHeight + gap);
      cells.push({
        ...content,
        row,
        column,
        x,
        y: top + band,
        width: cellWidth,
        height: cellHeight,
        labelX: x,
        labelY: top + Math.round(fontPx * 1.15),
      });
    });
  });
  const columns = Math.max(...grid.map((contents) => contents.length));
  const gridBottom = gap + grid.length * (band + cellHeight + gap);
  const width = columns * cellWidth + (columns + 1) * gap;
  return {
    width,
    height: gridBottom + band,
    fontPx,
    cells,
    captionX: gap,
    captionY: gridBottom + Math.round(fontPx * 1.05),
    captionWidth: width - 2 * gap,
  };
}

/** The cell scale that keeps the whole figure within maxPixels (at most `scale`). */
export function figureCellScale(
  base: { width: number; height: number },
  scale: number,
  maxPixels: number,
  grid: FigureGrid = figureGrid('styles'),
): number {
  let fitted = scale;
  for (let i = 0; i < 8; i++) {
    const layout = figureLayout(Math.round(base.width * fitted), Math.round(base.height * fitted), grid);
    const pixels = layout.width * layout.height;
    if (pixels <= maxPixels) return fitted;
    fitted *= Math.sqrt(maxPixels / pixels) * 0.999;
  }
  return fitted;
}
