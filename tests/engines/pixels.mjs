// Pixel arithmetic of the cross-engine smoke tier, on decoded PNGs (row 0 at the top).
import { PNG } from 'pngjs';

/** The default background, #4275fa. */
export const BACKGROUND = [0x42, 0x75, 0xfa];

export function decodeDataUrl(dataUrl) {
  if (typeof dataUrl !== 'string' || !dataUrl.startsWith('data:image/png;base64,')) throw new Error('not a PNG data URL');
  const png = PNG.sync.read(Buffer.from(dataUrl.slice(dataUrl.indexOf(',') + 1), 'base64'));
  return { width: png.width, height: png.height, data: png.data };
}

export function rgbAt(image, x, y) {
  const i = 4 * (Math.round(y) * image.width + Math.round(x));
  return [image.data[i], image.data[i + 1], image.data[i + 2]];
}

export const luma = ([r, g, b]) => 0.2126 * r + 0.7152 * g + 0.0722 * b;
const distance = (a, b) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));
export const isBackground = (rgb) => distance(rgb, BACKGROUND) <= 3;

/** Mean luma (0-255) over the model's pixels (not the background), their share and bounding box. */
export function modelStats(image) {
  let sum = 0,
    count = 0;
  let x0 = image.width,
    y0 = image.height,
    x1 = -1,
    y1 = -1;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      const rgb = rgbAt(image, x, y);
      if (isBackground(rgb)) continue;
      sum += luma(rgb);
      count++;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    }
  }
  return { meanLuma: count ? sum / count : 0, coverage: count / (image.width * image.height), box: { x0, y0, x1, y1 } };
}

/** Largest per-channel difference of two pictures over the columns [x0, x1). */
export function columnsDifference(a, b, x0, x1) {
  let max = 0;
  for (let y = 0; y < a.height; y++) for (let x = x0; x < x1; x++) max = Math.max(max, distance(rgbAt(a, x, y), rgbAt(b, x, y)));
  return max;
}

/** Share of pixels differing by more than `tolerance` in a channel. */
export function differingFraction(a, b, tolerance) {
  let differing = 0;
  for (let y = 0; y < a.height; y++)
    for (let x = 0; x < a.width; x++) if (distance(rgbAt(a, x, y), rgbAt(b, x, y)) > tolerance) differing++;
  return differing / (a.width * a.height);
}

export const colorDistance = distance;
