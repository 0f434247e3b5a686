/**
 * Picture-quality metrics of issue 11, on read-back images (row-major, any row order;
 * x parity is the window's, so 2x2 derivative quads start at even x):
 *   quad blockiness   mean |dK| of horizontal neighbours across a quad boundary / inside a quad
 *   facet contrast    mean |dK| of neighbours in different triangles / in the same triangle
 *   roughness         mean |dK| of neighbours / mean |K|
 *   picture error     mean |L - L_reference| where both pictures cover the pixel
 *   crawl index       mean |L(t+1) - L(t)| / mean |L(x+1) - L(x)| over an orbit's frames
 * All are pure functions of arrays, so they run in the report page and in Node tests.
 */

/** One value per pixel and which pixels the model covers. */
export interface ScalarImage {
  width: number;
  height: number;
  values: Float32Array;
  covered: Uint8Array;
}

/** A read-back as FloatImage gives it: RGBA floats, alpha 1 where the model is drawn. */
export interface RgbaImage {
  width: number;
  height: number;
  data: Float32Array;
}

/** Channel `channel` of an RGBA read-back, covered where alpha is 1. */
export function channelOf(image: RgbaImage, channel: number): ScalarImage {
  const count = image.width * image.height;
  const values = new Float32Array(count);
  const covered = new Uint8Array(count);
  for (let i = 0; i < count; i++) {
    values[i] = image.data[4 * i + channel];
    covered[i] = image.data[4 * i + 3] === 1 ? 1 : 0;
  }
  return { width: image.width, height: image.height, values, covered };
}

/** Rec. 709 luminance of the display values (the unclamped colour read-back). */
export function luminanceOf(image: RgbaImage): ScalarImage {
  const count = image.width * image.height;
  const values = new Float32Array(count);
  const covered = new Uint8Array(count);
  const d = image.data;
  for (let i = 0; i < count; i++) {
    values[i] = 0.2126 * d[4 * i] + 0.7152 * d[4 * i + 1] + 0.0722 * d[4 * i + 2];
    covered[i] = d[4 * i + 3] === 1 ? 1 : 0;
  }
  return { width: image.width, height: image.height, values, covered };
}

/** Mean of |a - b| over pairs; NaN when there are none. */
class MeanAbsolute {
  sum = 0;
  count = 0;
  add(difference: number): void {
    if (!Number.isFinite(difference)) return;
    this.sum += Math.abs(difference);
    this.count++;
  }
  get mean(): number {
    return this.count ? this.sum / this.count : NaN;
  }
}

/**
 * Quad blockiness: dFdx/dFdy are taken once per 2x2 quad, so a dFdx estimate is constant
 * over each quad and jumps between quads. 1 means no quad structure. Pairs across a hard
 * edge (`hardEdges`) are left out.
 */
export function quadBlockiness(image: ScalarImage, hardEdges?: HardEdges): number {
  const { width, height, values, covered } = image;
  const across = new MeanAbsolute();
  const inside = new MeanAbsolute();
  for (let y = 0; y < height; y++) {
    for (let x = 0; x + 1 < width; x++) {
      const i = y * width + x;
      if (!covered[i] || !covered[i + 1] || acrossHardEdge(hardEdges, i, i + 1)) continue;
      (x % 2 === 0 ? inside : across).add(values[i + 1] - values[i]);
    }
  }
  return across.mean / inside.mean;
}

/** Roughness: mean |dK| between 4-neighbours (both covered) over the mean |K| of covered pixels. */
export function roughness(image: ScalarImage): number {
  const { width, height, values, covered } = image;
  const steps = new MeanAbsolute();
  const level = new MeanAbsolute();
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      if (!covered[i]) continue;
      level.add(values[i]);
      if (x + 1 < width && covered[i + 1]) steps.add(values[i + 1] - values[i]);
      if (y + 1 < height && covered[i + width]) steps.add(values[i + width] - values[i]);
    }
  }
  return steps.mean / level.mean;
}

export interface TriangleImage {
  width: number;
  height: number;
  /** The id of the triangle each pixel shows (measure('triangle') channel 0). */
  triangle: Float32Array;
  /** View depth of each pixel (measure('triangle') channel 1), any unit. */
  depth: Float32Array;
  covered: Uint8Array;
}

/** Pixels whose shading normals turn by more than a crease angle lie across a hard edge. */
export interface HardEdges {
  /** View-space shading normal n per pixel, 3 floats each (measure('color') in the normal view, decoded). */
  normals: Float32Array;
  /** Pairs whose normals' dot product is below this are across a hard edge and left out. */
  minCosine: number;
}

function acrossHardEdge(hardEdges: HardEdges | undefined, i: number, j: number): boolean {
  if (!hardEdges) return false;
  const n = hardEdges.normals;
  return n[3 * i] * n[3 * j] + n[3 * i + 1] * n[3 * j + 1] + n[3 * i + 2] * n[3 * j + 2] < hardEdges.minCosine;
}

/**
 * Facet contrast: a curvature that is piecewise constant per triangle jumps where the
 * triangle changes. Each pair of neighbours across a triangle edge (pixels p in A, p + 1 in
 * B, along a row or a column) is compared with the two pairs beside it on the same line,
 * inside A (p - 1, p) and inside B (p + 1, p + 2): the ratio is sum |dK| across / sum of the
 * mean of those two. The comparison is local and in the same direction, so neither where
 * triangles are small on screen (where |dK| per pixel is large and most pairs cross an edge)
 * nor which way the field varies can bias it: a smooth field reads 1 (exactly 1 for a linear
 * one), a continuous interpolated one about 1 or less, a piecewise-constant one Infinity.
 * Neighbours whose depths differ by more than `maxDepthStepPerDepth` x their depth are
 * across a silhouette or an occlusion, and pairs across a hard edge (`hardEdges`, where the
 * mesh was split on purpose) are left out.
 */
export function facetContrast(curvature: ScalarImage, triangles: TriangleImage, maxDepthStepPerDepth: number, hardEdges?: HardEdges): number {
  const { width, height, values } = curvature;
  if (triangles.width !== width || triangles.height !== height) throw new Error('facetContrast: the curvature and triangle images differ in size');
  const covered = (i: number) => curvature.covered[i] && triangles.covered[i] && Number.isFinite(values[i]);
  const continuous = (i: number, j: number) => {
    if (!covered(i) || !covered(j)) return false;
    const za = triangles.depth[i];
    const zb = triangles.depth[j];
    return Math.abs(za - zb) <= maxDepthStepPerDepth * Math.min(za, zb) && !acrossHardEdge(hardEdges, i, j);
  };
  const id = triangles.triangle;
  let across = 0;
  let expected = 0;
  // a line of pixels: start index, step between neighbours, number of pixels
  const scan = (start: number, step: number, count: number) => {
    for (let k = 1; k + 2 < count; k++) {
      const before = start + (k - 1) * step, p = before + step, q = p + step, after = q + step;
      if (id[p] === id[q] || id[before] !== id[p] || id[after] !== id[q]) continue;
      if (!continuous(before, p) || !continuous(p, q) || !continuous(q, after)) continue;
      across += Math.abs(values[q] - values[p]);
      expected += (Math.abs(values[p] - values[before]) + Math.abs(values[after] - values[q])) / 2;
    }
  };
  for (let y = 0; y < height; y++) scan(y * width, 1, width);
  for (let x = 0; x < width; x++) scan(x, width, height);
  return across / expected;
}

export interface PictureError {
  /** Mean |L - L_reference| over pixels both pictures cover. */
  mean: number;
  p95: number;
  pixels: number;
  /** Share of pixels covered in one picture only. */
  coverageMismatch: number;
}

export function pictureError(picture: ScalarImage, reference: ScalarImage): PictureError {
  if (picture.width !== reference.width || picture.height !== reference.height) throw new Error('pictureError: the pictures differ in size');
  const differences: number[] = [];
  let mismatch = 0;
  for (let i = 0; i < picture.values.length; i++) {
    const a = picture.covered[i];
    const b = reference.covered[i];
    if (a !== b) mismatch++;
    else if (a) differences.push(Math.abs(picture.values[i] - reference.values[i]));
  }
  const sorted = Float64Array.from(differences).sort();
  let sum = 0;
  for (const d of sorted) sum += d;
  return {
    mean: sorted.length ? sum / sorted.length : NaN,
    p95: sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(0.95 * sorted.length))] : NaN,
    pixels: sorted.length,
    coverageMismatch: mismatch / picture.values.length,
  };
}

export interface CrawlIndex {
  /** Mean |L(t+1) - L(t)| over pixels covered in both frames. */
  temporal: number;
  /** Mean |L(x+1) - L(x)| over horizontal neighbours covered in the same frame, all frames. */
  spatial: number;
  /** temporal / spatial: frame-to-frame flicker in units of the picture's own contrast. */
  index: number;
}

/** Crawl of an orbit's luminance frames (at least two, all the same size). */
export function crawlIndex(frames: ScalarImage[]): CrawlIndex {
  if (frames.length < 2) throw new Error('crawlIndex: needs at least two frames');
  const temporal = new MeanAbsolute();
  const spatial = new MeanAbsolute();
  for (let t = 0; t < frames.length; t++) {
    const frame = frames[t];
    const { width, height, values, covered } = frame;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x + 1 < width; x++) {
        const i = y * width + x;
        if (covered[i] && covered[i + 1]) spatial.add(values[i + 1] - values[i]);
      }
    }
    if (t === 0) continue;
    const previous = frames[t - 1];
    if (previous.width !== width || previous.height !== height) throw new Error('crawlIndex: the frames differ in size');
    for (let i = 0; i < values.length; i++) if (covered[i] && previous.covered[i]) temporal.add(values[i] - previous.values[i]);
  }
  return { temporal: temporal.mean, spatial: spatial.mean, index: temporal.mean / spatial.mean };
}

/** The points no other point beats in both cost and error (lowest cost first). */
export function paretoFrontOf<T>(points: readonly T[], cost: (p: T) => number, error: (p: T) => number): T[] {
  const sorted = points.filter((p) => Number.isFinite(cost(p)) && Number.isFinite(error(p))).sort((a, b) => cost(a) - cost(b) || error(a) - error(b));
  const front: T[] = [];
  let best = Infinity;
  for (const point of sorted) {
    if (error(point) < best) {
      front.push(point);
      best = error(point);
    }
  }
  return front;
}
