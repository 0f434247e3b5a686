/**
 * The figure's grid, as in the paper's figures: rows = styles, columns = plain | enhanced.
 * Each cell has its label in a band above it (so the picture itself is untouched) and the
 * figure ends with a caption line. Pure geometry; Exporter draws it.
 */
import type { ModeId } from '../settings/modes.ts';

export const FIGURE_ROWS: readonly (readonly [ModeId, ModeId])[] = [
  ['blinn-phong', 'enhanced-blinn-phong'],
  ['toon', 'enhanced-toon'],
  ['gooch', 'enhanced-gooch'],
];

export interface FigureCell {
  mode: ModeId;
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

export function figureLayout(cellWidth: number, cellHeight: number): FigureLayout {
  const fontPx = Math.max(12, Math.round(Math.min(cellHeight, cellWidth) / 28));
  const gap = Math.round(fontPx * 0.6);
  const band = Math.round(fontPx * 1.6);
  const cells: FigureCell[] = [];
  FIGURE_ROWS.forEach((modes, row) => {
    modes.forEach((mode, column) => {
      const x = gap + column * (cellWidth + gap);
      const top = gap + row * (band + cellHeight + gap);
      cells.push({
        mode,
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
  const gridBottom = gap + FIGURE_ROWS.length * (band + cellHeight + gap);
  const width = 2 * cellWidth + 3 * gap;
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
export function figureCellScale(base: { width: number; height: number }, scale: number, maxPixels: number): number {
  let fitted = scale;
  for (let i = 0; i < 8; i++) {
    const layout = figureLayout(Math.round(base.width * fitted), Math.round(base.height * fitted));
    const pixels = layout.width * layout.height;
    if (pixels <= maxPixels) return fitted;
    fitted *= Math.sqrt(maxPixels / pixels) * 0.999;
  }
  return fitted;
}
