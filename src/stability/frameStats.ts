/** Counting what a float colour read-back holds: pure, so pages and Node tests share it. */

/** NaN / Inf / range counts of a float colour read-back (alpha 1 = model pixel). */
export interface FrameStats {
  pixels: number;
  modelPixels: number;
  nan: number;
  inf: number;
  negative: number;
  /** largest finite channel value over model pixels */
  max: number;
  /** model pixels with a channel above 1 (clipped on the display) */
  aboveOne: number;
  /** background pixels that are not exactly (0, 0, 0, 0) */
  dirtyBackground: number;
}

export function frameStats(data: ArrayLike<number>): FrameStats {
  const stats: FrameStats = {
    pixels: data.length / 4,
    modelPixels: 0,
    nan: 0,
    inf: 0,
    negative: 0,
    max: 0,
    aboveOne: 0,
    dirtyBackground: 0,
  };
  for (let i = 0; i < data.length; i += 4) {
    const alpha = data[i + 3];
    if (alpha !== 1) {
      if (alpha !== 0 || data[i] !== 0 || data[i + 1] !== 0 || data[i + 2] !== 0) stats.dirtyBackground++;
      if (Number.isNaN(alpha)) stats.nan++;
      continue;
    }
    stats.modelPixels++;
    let above = false;
    for (let c = 0; c < 3; c++) {
      const v = data[i + c];
      if (Number.isNaN(v)) stats.nan++;
      else if (!Number.isFinite(v)) stats.inf++;
      else {
        if (v < 0) stats.negative++;
        if (v > 1) above = true;
        if (v > stats.max) stats.max = v;
      }
    }
    if (above) stats.aboveOne++;
  }
  return stats;
}
