/**
 * Hard edges on fandisk ($MODELS_DIR, default ../shared/models, loaded through the file
 * input): on both faces of a crease, a few pixels from the edge, the normal view shows each
 * face's own flat normal, and enhanced Blinn-Phong draws the crease as a dark line (its bend
 * is the curvature there, src/geometry/creaseCurvature.ts); with hard edges off the normals
 * blend across it. The crease pixels are found from the surface
 * positions alone (measure('position')), which do not depend on the setting under test.
 * Skipped, naming the folder, where fandisk is absent.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openApp, pixelAt, snapshotPixels, type Pixels } from './support/appPage.ts';
import { chooseFile, shownMessages } from './support/badInputCorpus.ts';

const repositoryRoot = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const modelsDir = resolve(repositoryRoot, process.env.MODELS_DIR ?? '../shared/models');
const fandiskPath = resolve(modelsDir, 'fandisk.obj');
/** An oblique view in which the big front face and the narrow side face meet at a vertical crease. */
const VIEW = { cameraAzimuth: 40, cameraElevation: 30 };
/** Pixels from the edge at which each face is read. */
const NEAR = 3;
const FAR = 8;

interface CrossingPixels {
  y: number;
  /** The crease lies between x - 1 and x + 1; left face at x - NEAR..x - FAR, right at x + NEAR..x + FAR. */
  x: number;
  /** Angle between the two faces' geometric normals (from the positions), degrees. */
  fold: number;
}

/** Rows where a horizontal line crosses a crease of more than 60 degrees between two flat faces, seen in the position image. */
async function findCreaseCrossings(page: Page): Promise<CrossingPixels[]> {
  return page.evaluate(
    async ({ near, far }) => {
      const { data, width, height } = await window.shading.measure('position');
      const at = (x: number, y: number) => {
        const o = (y * width + x) * 4;
        return [data[o], data[o + 1], data[o + 2], data[o + 3]];
      };
      const covered = (x: number, y: number) =>
        x >= 0 && y >= 0 && x < width - 1 && y < height - 1 && at(x, y)[3] > 0.5 && at(x + 1, y)[3] > 0.5 && at(x, y + 1)[3] > 0.5;
      // The face's normal from the positions of the pixel and its right and upper neighbours.
      const geometric = (x: number, y: number) => {
        const p = at(x, y),
          px = at(x + 1, y),
          py = at(x, y + 1);
        const u = [px[0] - p[0], px[1] - p[1], px[2] - p[2]],
          v = [py[0] - p[0], py[1] - p[1], py[2] - p[2]];
        const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        const length = Math.hypot(n[0], n[1], n[2]);
        return [n[0] / length, n[1] / length, n[2] / length];
      };
      const angle = (a: number[], b: number[]) =>
        (Math.acos(Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))) * 180) / Math.PI;
      const found: { x: number; y: number; fold: number }[] = [];
      for (let y = 2; y < height - 2; y += 2) {
        for (let x = far + 2; x < width - far - 2; x++) {
          let flat = true;
          for (let d = near; d <= far + 1 && flat; d++) flat = covered(x - d, y) && covered(x + d, y);
          if (!flat) continue;
          const left = geometric(x - near, y),
            right = geometric(x + near, y);
          const fold = angle(left, right);
          if (fold < 60) continue;
          // Each side one flat face over the pixels read (and one more), and the same surface: no depth jump across.
          for (let d = near; d <= far + 1 && flat; d++)
            flat = angle(geometric(x - d, y), left) < 1 && angle(geometric(x + d, y), right) < 1;
          const pixelStep = Math.hypot(...[0, 1, 2].map((i) => at(x - near, y)[i] - at(x - near - 1, y)[i]));
          const across = Math.hypot(...[0, 1, 2].map((i) => at(x + near, y)[i] - at(x - near, y)[i]));
          if (flat && across < 4 * near * pixelStep) {
            found.push({ x, y, fold });
            x += 2 * far;
          }
        }
      }
      return found;
    },
    { near: NEAR, far: FAR },
  );
}

interface Reading {
  /** Angle between the normal-view normals on the two faces, NEAR pixels from the edge. */
  acrossNear: number;
  /** The largest change of the normal over NEAR..FAR pixels within either face. */
  withinFace: number;
  /** |luminance right - luminance left| of enhanced Blinn-Phong, FAR pixels from the edge (nearer, the crease's own mark darkens both sides). */
  luminanceStep: number;
  /** The largest |curvature of n'| within a pixel of the edge, and FAR pixels into either face. */
  curvatureAtEdge: number;
  curvatureFar: number;
  /** How much darker the edge (within a pixel) is than the brighter face FAR pixels away, in enhanced Blinn-Phong. */
  edgeDarkening: number;
}

async function readCrossings(page: Page, crossings: CrossingPixels[]): Promise<Reading[]> {
  return page.evaluate(
    async ({ crossings, near, far }) => {
      await window.shading.set({ mode: 'normal' });
      const normals = await window.shading.measure('color');
      await window.shading.set({ mode: 'enhanced-blinn-phong' });
      const colours = await window.shading.measure('color');
      const curvatures = await window.shading.measure('curvature');
      const { width } = normals;
      const curvature = (x: number, y: number) => Math.abs(curvatures.data[(y * width + x) * 4]);
      const normal = (x: number, y: number) => {
        const o = (y * width + x) * 4;
        return [0, 1, 2].map((i) => 2 * normals.data[o + i] - 1);
      };
      const luminance = (x: number, y: number) => {
        const o = (y * width + x) * 4;
        return 0.2126 * colours.data[o] + 0.7152 * colours.data[o + 1] + 0.0722 * colours.data[o + 2];
      };
      const angle = (a: number[], b: number[]) =>
        (Math.acos(Math.min(1, (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(a[0], a[1], a[2]) * Math.hypot(b[0], b[1], b[2])))) *
          180) /
        Math.PI;
      return crossings.map(({ x, y }) => ({
        acrossNear: angle(normal(x - near, y), normal(x + near, y)),
        withinFace: Math.max(angle(normal(x - near, y), normal(x - far, y)), angle(normal(x + near, y), normal(x + far, y))),
        luminanceStep: Math.abs(luminance(x + far, y) - luminance(x - far, y)),
        curvatureAtEdge: Math.max(curvature(x - 1, y), curvature(x, y), curvature(x + 1, y)),
        curvatureFar: Math.max(curvature(x - far, y), curvature(x + far, y)),
        edgeDarkening:
          Math.max(luminance(x - far, y), luminance(x + far, y)) - Math.min(luminance(x - 1, y), luminance(x, y), luminance(x + 1, y)),
      }));
    },
    { crossings, near: NEAR, far: FAR },
  );
}

/** A size x size crop around (x, yTop) of a snapshot, enlarged 3x (nearest neighbour). */
function crop3x(pixels: Pixels, x: number, yTop: number, size: number): PNG {
  const out = new PNG({ width: size * 3, height: size * 3 });
  for (let j = 0; j < size * 3; j++) {
    for (let i = 0; i < size * 3; i++) {
      const [r, g, b] = pixelAt(
        pixels,
        Math.min(pixels.width - 1, Math.max(0, x - size / 2 + Math.floor(i / 3))),
        Math.min(pixels.height - 1, Math.max(0, yTop - size / 2 + Math.floor(j / 3))),
      );
      out.data.set([r, g, b, 255], (j * size * 3 + i) * 4);
    }
  }
  return out;
}

/** Crops side by side in rows: [[a, b], [c, d]] with a 6-px gap. */
function grid(rows: PNG[][]): Buffer {
  const cell = rows[0][0].width,
    gap = 6;
  const sheet = new PNG({ width: rows[0].length * (cell + gap) - gap, height: rows.length * (cell + gap) - gap });
  sheet.data.fill(255);
  rows.forEach((row, r) => row.forEach((image, c) => PNG.bitblt(image, sheet, 0, 0, cell, cell, c * (cell + gap), r * (cell + gap))));
  return PNG.sync.write(sheet);
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

test("fandisk: hard edges keep each face's flat normal up to the crease, and the enhancement marks the crease with its bend; off, the normals blend", async ({
  page,
}, testInfo) => {
  test.skip(!existsSync(fandiskPath), `fandisk.obj not found in ${modelsDir} (set MODELS_DIR to the folder of the scanned models)`);
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await openApp(page);
  await page.evaluate((view) => window.shading.set(view), VIEW);
  await chooseFile(page, { name: 'fandisk.obj', bytes: new Uint8Array(readFileSync(fandiskPath)) });
  // The default 'auto' finds fandisk's creases (unit tests: 700 edges at 60 degrees).
  expect(await page.evaluate(() => window.shading.get().creases)).toBe('auto');
  expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({
    triangleCount: 12_946,
    vertexCount: 6475 + 710,
    creaseAngle: 60,
    creaseEdgeCount: 700,
  });

  const crossings = await findCreaseCrossings(page);
  expect(crossings.length, 'rows crossing a crease between two flat faces').toBeGreaterThanOrEqual(10);
  const hard = await readCrossings(page, crossings);
  const middle = crossings[Math.floor(crossings.length / 2)];
  const snapshotOf = async (mode: string) => {
    await page.evaluate((m) => window.shading.set({ mode: m as 'normal' }), mode);
    return snapshotPixels(page);
  };
  const hardPictures = [await snapshotOf('normal'), await snapshotOf('enhanced-blinn-phong')];

  // Off: the loaded file is prepared again without splitting (still fandisk, not the built-in model).
  await page.evaluate(() => window.shading.set({ creases: 'off' }));
  expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({
    triangleCount: 12_946,
    vertexCount: 6475,
    creaseAngle: 0,
    creaseEdgeCount: 0,
  });
  const off = await readCrossings(page, crossings);
  const offPictures = [await snapshotOf('normal'), await snapshotOf('enhanced-blinn-phong')];

  const range = (values: number[]) => `${Math.min(...values).toFixed(2)}..${Math.max(...values).toFixed(2)}`;
  console.log(
    `hard: across ${range(hard.map((r) => r.acrossNear))}, within ${range(hard.map((r) => r.withinFace))}, step ${range(hard.map((r) => r.luminanceStep))}; off: across ${range(off.map((r) => r.acrossNear))}, within ${range(off.map((r) => r.withinFace))}, step ${range(off.map((r) => r.luminanceStep))}; folds ${range(crossings.map((c) => c.fold))}`,
  );
  const hardStep = median(hard.map((r) => r.luminanceStep)),
    offStep = median(off.map((r) => r.luminanceStep));
  console.log(
    `${crossings.length} crossings; median luminance step FAR px from the edge: hard ${hardStep.toFixed(3)}, off ${offStep.toFixed(3)}; median normal angle across: hard ${median(hard.map((r) => r.acrossNear)).toFixed(1)}, off ${median(off.map((r) => r.acrossNear)).toFixed(1)} degrees`,
  );
  for (let i = 0; i < crossings.length; i++) {
    const where = `crease crossing at (${crossings[i].x}, ${crossings[i].y}), fold ${crossings[i].fold.toFixed(1)} degrees`;
    // Hard: each face's own flat normal, NEAR pixels from the edge: the normals differ by the fold, and not within a face.
    expect(Math.abs(hard[i].acrossNear - crossings[i].fold), `${where}: hard, normals across`).toBeLessThan(3);
    expect(hard[i].withinFace, `${where}: hard, normal within each face`).toBeLessThan(5);
    // Off: the vertex normals on the edge are averaged over both faces, and the blend reaches NEAR pixels in.
    expect(off[i].acrossNear, `${where}: off, normals across`).toBeLessThan(crossings[i].fold - 5);
    expect(off[i].withinFace, `${where}: off, normal within each face`).toBeGreaterThan(10);
  }
  // ...and the enhancement still marks the crease: its bend (creaseCurvature.ts) is the
  // curvature there, the flat faces have none, and the edge is drawn darker than the faces.
  console.log(
    `hard: curvature at the edge ${range(hard.map((r) => r.curvatureAtEdge))}, ${FAR} px in ${range(hard.map((r) => r.curvatureFar))}; edge darkening ${range(hard.map((r) => r.edgeDarkening))}`,
  );
  expect(median(hard.map((r) => r.curvatureAtEdge))).toBeGreaterThan(10 * Math.max(1, median(hard.map((r) => r.curvatureFar))));
  expect(median(hard.map((r) => r.edgeDarkening))).toBeGreaterThan(0.1);
  expect(median(off.map((r) => r.acrossNear))).toBeLessThan(median(crossings.map((c) => c.fold)) - 30);

  // Crops for the eye: rows normal view, enhanced Blinn-Phong; columns hard, off.
  const yTop = hardPictures[0].height - 1 - middle.y;
  const sheet = grid([0, 1].map((row) => [crop3x(hardPictures[row], middle.x, yTop, 64), crop3x(offPictures[row], middle.x, yTop, 64)]));
  writeFileSync(testInfo.outputPath('fandisk-crease-3x.png'), sheet);
  await testInfo.attach('fandisk crease, 3x: normal view and enhanced Blinn-Phong; hard edges auto (left) and off (right)', {
    body: sheet,
    contentType: 'image/png',
  });

  expect(await shownMessages(page)).toEqual([]);
  expect(errors).toEqual([]);
});

// With the vertex estimator the Worker keeps the mesh's arrays for the curvatures it answers
// at once; with a screen-space one it gives them to the app, and the new crease setting must
// bring back those of the model being prepared, not of the one shown when it was asked.
for (const estimator of ['vertex', 'shape-operator'])
  test(`the crease setting comes from the URL, and a change while a new model is being prepared applies to that model (${estimator})`, async ({
    page,
  }) => {
    // A 200-triangle capsule: 100 edges above 30 degrees, none above 60 (npm run measure:creases).
    await openApp(page, `model=capsule&tessellation=200&creases=on&creaseAngle=30&curvatureMethod=${estimator}`);
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({
      triangleCount: 180,
      vertexCount: 92 + 110,
      creaseAngle: 30,
      creaseEdgeCount: 100,
    });
    await page.evaluate(() => window.shading.set({ creases: 'off' }));
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ vertexCount: 92, creaseAngle: 0, creaseEdgeCount: 0 });

    // The model's preparation is still running when the crease setting changes: it must not be cancelled.
    await page.evaluate(async () => {
      const modelChange = window.shading.set({ model: 'bumpy' });
      const creaseChange = window.shading.set({ model: 'capsule', creases: 'on', creaseAngle: 30 });
      await Promise.all([modelChange, creaseChange]);
    });
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({ triangleCount: 180, creaseEdgeCount: 100 });
    await page.evaluate(async () => {
      const modelChange = window.shading.set({ model: 'bumpy' });
      const creaseChange = window.shading.set({ creases: 'off' });
      await Promise.all([modelChange, creaseChange]);
    });
    expect(await page.evaluate(() => window.shading.modelInfo())).toMatchObject({
      triangleCount: 81_920,
      vertexCount: 40_962,
      creaseEdgeCount: 0,
    });
    expect(await shownMessages(page)).toEqual([]);
  });
