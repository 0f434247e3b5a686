import { test, expect } from '@playwright/test';
import {
  channelOf,
  crawlIndex,
  facetContrast,
  luminanceOf,
  paretoFrontOf,
  pictureError,
  quadBlockiness,
  roughness,
  type ScalarImage,
  type TriangleImage,
} from '../../src/report/pictureQuality.ts';

const W = 64;
const H = 48;

function image(value: (x: number, y: number) => number, covered: (x: number, y: number) => boolean = () => true): ScalarImage {
  const values = new Float32Array(W * H);
  const mask = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      values[y * W + x] = value(x, y);
      mask[y * W + x] = covered(x, y) ? 1 : 0;
    }
  }
  return { width: W, height: H, values, covered: mask };
}

function triangles(id: (x: number, y: number) => number, depth: (x: number, y: number) => number = () => 5): TriangleImage {
  const ids = image(id);
  const depths = image(depth);
  return { width: W, height: H, triangle: ids.values, depth: depths.values, covered: ids.covered };
}

test('quad blockiness: a smooth ramp is 1, a 2x2-blocky image is above 1, blocks off the quad grid are below 1', () => {
  expect(quadBlockiness(image((x, y) => 0.3 * x + 0.1 * y))).toBeCloseTo(1, 5);
  // ramp plus a step of 3 between quads: inside steps 1, across steps 1 + 3
  expect(quadBlockiness(image((x) => x + 3 * Math.floor(x / 2)))).toBeCloseTo(4, 5);
  // the same blocks shifted by one pixel: the jumps are inside the quads
  expect(quadBlockiness(image((x) => x + 3 * Math.floor((x + 1) / 2)))).toBeCloseTo(1 / 4, 5);
  // a constant over each quad (the dFdx case): no change inside, so no finite ratio
  expect(quadBlockiness(image((x) => Math.floor(x / 2)))).toBe(Infinity);
});

test('quad blockiness counts only pairs of covered pixels', () => {
  // blocky where uncovered, smooth where covered: 1
  const covered = (x: number) => x < 32;
  expect(quadBlockiness(image((x) => (x < 32 ? x : 100 * Math.floor(x / 2)), covered))).toBeCloseTo(1, 5);
  expect(
    quadBlockiness(
      image(
        () => 1,
        () => false,
      ),
    ),
  ).toBeNaN();
});

test('roughness: 0 for a constant, 2 for a +-1 checkerboard, independent of the curvature scale', () => {
  expect(roughness(image(() => 0.7))).toBe(0);
  const checker = (x: number, y: number) => ((x + y) % 2 === 0 ? 1 : -1);
  expect(roughness(image(checker))).toBeCloseTo(2, 5);
  expect(roughness(image((x, y) => 3 * checker(x, y)))).toBeCloseTo(2, 5);
  // a gentle ramp on a large level is smooth: steps 0.01 against a level of about 10
  expect(roughness(image((x) => 10 + 0.01 * x))).toBeLessThan(0.001);
});

test('facet contrast: 1 when the triangles do not show, the step ratio when they do', () => {
  const stripes = triangles((x) => Math.floor(x / 4));
  expect(
    facetContrast(
      image((x, y) => x + y),
      stripes,
      0.1,
    ),
  ).toBeCloseTo(1, 5);
  // a step of 5 at every triangle edge on top of unit steps: across 6, inside 1
  expect(
    facetContrast(
      image((x, y) => x + y + 5 * Math.floor(x / 4)),
      stripes,
      0.1,
    ),
  ).toBeCloseTo(6, 5);
});

test('facet contrast compares each edge with its own two triangles: small triangles where |dK| is large are no facets', () => {
  // left: 16-px triangles, unit steps; right: 2x2-px triangles and steps of 4, no jumps at their edges
  const curvature = image((x, y) => (x < 32 ? x + y : 4 * x + 4 * y));
  const mixed = triangles(
    (x, y) => (x < 32 ? Math.floor(x / 16) : 1000 + Math.floor(y / 2) * W + Math.floor(x / 2)),
    (x) => (x < 32 ? 5 : 9),
  );
  expect(facetContrast(curvature, mixed, 0.1)).toBeCloseTo(1, 5);
  // the same two regions with a step of 2 at every edge of the small triangles: across 6 against inside 4
  const stepped = image((x, y) => (x < 32 ? x + y : 4 * x + 4 * y + 2 * Math.floor(x / 2) + 2 * Math.floor(y / 2)));
  // (the left half's edges, at ratio 1, pull the pooled value a little below)
  const steppedContrast = facetContrast(stepped, mixed, 0.1);
  expect(steppedContrast).toBeGreaterThan(1.45);
  expect(steppedContrast).toBeLessThanOrEqual(1.5);
});

test('facet contrast of a linearly interpolated random field on a triangulation is at most about 1', () => {
  // 8-px grid cells split along the diagonal, random vertex values, linear interpolation
  const cell = 8;
  let seed = 7;
  const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  const vertex = Array.from({ length: (W / cell + 2) * (H / cell + 2) }, random);
  const at = (i: number, j: number) => vertex[j * (W / cell + 2) + i];
  const field = (x: number, y: number) => {
    const [u, v] = [(x + 0.5) / cell, (y + 0.5) / cell];
    const [i, j] = [Math.floor(u), Math.floor(v)];
    const [s, t] = [u - i, v - j];
    return s >= t
      ? at(i, j) + s * (at(i + 1, j) - at(i, j)) + t * (at(i + 1, j + 1) - at(i + 1, j))
      : at(i, j) + t * (at(i, j + 1) - at(i, j)) + s * (at(i + 1, j + 1) - at(i, j + 1));
  };
  const ids = triangles((x, y) => {
    const [u, v] = [(x + 0.5) / cell, (y + 0.5) / cell];
    return 2 * (Math.floor(v) * 100 + Math.floor(u)) + (u - Math.floor(u) >= v - Math.floor(v) ? 0 : 1);
  });
  const contrast = facetContrast(image(field), ids, 0.1);
  expect(contrast).toBeGreaterThan(0.5);
  expect(contrast).toBeLessThan(1.05);
  // the same values held constant over each triangle (a faceted picture) read far above
  const faceted = image((x, y) => ids.triangle[y * W + x] % 7);
  expect(facetContrast(faceted, ids, 0.1)).toBe(Infinity);
});

test('facet contrast is local and in one direction: a smooth field on long thin triangles reads 1', () => {
  // K varies along x only, faster and faster; the triangles are 3-px-wide columns, so pairs
  // inside a triangle are mostly vertical (dK = 0). Compared with whole-triangle means this read 2.
  const columns = triangles((x) => Math.floor(x / 3));
  expect(
    facetContrast(
      image((x) => 0.01 * x * x),
      columns,
      0.1,
    ),
  ).toBeCloseTo(1, 5);
});

test('facet contrast leaves out pairs across a hard edge when the normals are given', () => {
  const stripes = triangles((x) => Math.floor(x / 4));
  // a jump of 10 at x = 32, where the shading normal turns by 90 degrees (a crease), on a ramp
  const curvature = image((x, y) => x + y + (x >= 32 ? 10 : 0));
  const normals = new Float32Array(3 * W * H);
  for (let i = 0; i < W * H; i++) normals.set(i % W >= 32 ? [1, 0, 0] : [0, 0, 1], 3 * i);
  expect(facetContrast(curvature, stripes, 0.1)).toBeGreaterThan(1.1);
  expect(facetContrast(curvature, stripes, 0.1, { normals, minCosine: Math.cos(Math.PI / 6) })).toBeCloseTo(1, 5);
});

test('facet contrast leaves out pairs across an occlusion (a depth jump)', () => {
  // the right half is another part of the model, much further away, with other curvature
  const far = (x: number) => x >= 32;
  const curvature = image((x, y) => (far(x) ? 50 : x + y));
  const occluded = triangles(
    (x) => (far(x) ? 1000 + Math.floor(x / 4) : Math.floor(x / 4)),
    (x) => (far(x) ? 9 : 5),
  );
  expect(facetContrast(curvature, occluded, 0.1)).toBeCloseTo(1, 5);
  // the same jump read as a mesh edge (a huge allowed depth step) counts
  expect(facetContrast(curvature, occluded, 10)).toBeGreaterThan(2);
});

test('picture error: 0 for the same picture, the offset for a shifted one, coverage mismatch counted', () => {
  const reference = image((x, y) => 0.2 + 0.005 * x + 0.002 * y);
  expect(pictureError(reference, reference)).toMatchObject({ mean: 0, p95: 0, pixels: W * H, coverageMismatch: 0 });
  const brighter = pictureError(
    image((x, y) => 0.3 + 0.005 * x + 0.002 * y),
    reference,
  );
  expect(brighter.mean).toBeCloseTo(0.1, 5);
  const smaller = pictureError(
    image(
      (x, y) => 0.2 + 0.005 * x + 0.002 * y,
      (x) => x < 48,
    ),
    reference,
  );
  expect(smaller.coverageMismatch).toBeCloseTo(0.25, 5);
  expect(smaller.pixels).toBe((W * H * 3) / 4);
});

test('crawl index: 0 for a still picture, 1 for a ramp moving one pixel a frame', () => {
  const still = Array.from({ length: 5 }, () => image((x, y) => Math.sin(x / 3) + Math.cos(y / 5)));
  expect(crawlIndex(still).temporal).toBe(0);
  expect(crawlIndex(still).index).toBe(0);
  const moving = Array.from({ length: 5 }, (_, t) => image((x) => 0.01 * (x - t)));
  const crawl = crawlIndex(moving);
  expect(crawl.temporal).toBeCloseTo(0.01, 6);
  expect(crawl.spatial).toBeCloseTo(0.01, 6);
  expect(crawl.index).toBeCloseTo(1, 5);
  // doubling the contrast of the same motion leaves the index unchanged
  expect(crawlIndex(Array.from({ length: 5 }, (_, t) => image((x) => 0.02 * (x - t)))).index).toBeCloseTo(1, 5);
  expect(() => crawlIndex(still.slice(0, 1))).toThrow(/two frames/);
});

test('read-back helpers: alpha 1 marks coverage, luminance is Rec. 709', () => {
  const data = new Float32Array([1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 0, 2, 0.5, 0, 1]);
  const rgba = { width: 2, height: 2, data };
  const luminance = luminanceOf(rgba);
  expect([...luminance.covered]).toEqual([1, 1, 0, 1]);
  expect(luminance.values[0]).toBeCloseTo(0.2126, 5);
  expect(luminance.values[1]).toBeCloseTo(0.7152, 5);
  expect(luminance.values[3]).toBeCloseTo(2 * 0.2126 + 0.5 * 0.7152, 5);
  expect([...channelOf(rgba, 1).values]).toEqual([0, 1, 0, 0.5]);
});

test('Pareto front: the cheapest, then each point that lowers the error', () => {
  const points = [
    { name: 'a', ms: 10, error: 0.5 },
    { name: 'b', ms: 20, error: 0.6 },
    { name: 'c', ms: 30, error: 0.1 },
    { name: 'd', ms: 5, error: 0.9 },
    { name: 'e', ms: 40, error: NaN },
  ];
  expect(
    paretoFrontOf(
      points,
      (p) => p.ms,
      (p) => p.error,
    ).map((p) => p.name),
  ).toEqual(['d', 'a', 'c']);
});
