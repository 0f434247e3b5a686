import { test, expect } from './support/test.ts';
import { openApp, waitForStillFrame, snapshotPixels, columnsDifference } from './support/appPage.ts';

type Resources = { geometries: number; textures: number; programs: number; attributes: string[]; depthGradientPass: boolean };

test('data exist only while a mode needs them: smoothed normals, vertex curvature, the Hessian target', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=blinn-phong');
  // The first still frame allocates its target (a texture) and compiles its filter once;
  // counted from after it, so that it cannot fall between two readings depending on timing.
  await waitForStillFrame(page);
  // each reading after the state's still frame, whose target and triangle then exist
  const at = async (patch: Record<string, unknown>): Promise<Resources> => {
    await page.evaluate((p) => window.shading.set(p), patch);
    await waitForStillFrame(page);
    return page.evaluate(() => window.shading.resources());
  };

  const plain = await at({});
  expect(plain.attributes).toEqual(['normal', 'position']);
  expect(plain.depthGradientPass).toBe(false);

  // the default vertex estimator: the pair K(n_b), K(n_s) of n' beside n_s (K(n) alone is not read)
  const sharpened = await at({ mode: 'enhanced-blinn-phong' });
  expect(sharpened.attributes).toEqual(['normal', 'position', 'sharpeningCurvature', 'smoothNormal']);

  const screenSpace = await at({ curvatureMethod: 'shape-operator' });
  expect(screenSpace.attributes).toEqual(['normal', 'position', 'smoothNormal']);

  // an enhanced normal view needs n_s, no curvature
  const enhancedNormals = await at({ mode: 'enhanced-normal', curvatureMethod: 'vertex' });
  expect(enhancedNormals.attributes).toEqual(['normal', 'position', 'smoothNormal']);

  const hessian = await at({ mode: 'curvature', curvatureMethod: 'hessian' });
  expect(hessian.depthGradientPass).toBe(true);
  expect(hessian.textures).toBe(plain.textures + 1);

  const vertex = await at({ curvatureMethod: 'vertex' });
  expect(vertex.attributes).toEqual(['normal', 'position', 'vertexCurvature']);
  expect(vertex.depthGradientPass).toBe(false);
  expect(vertex.textures).toBe(plain.textures);

  const backToPlain = await at({ mode: 'lambert' });
  expect(backToPlain.attributes).toEqual(['normal', 'position']);
  expect(backToPlain.textures).toBe(plain.textures);
  // the mesh's replaced geometries are disposed: the mesh and the still frame's triangle remain
  expect(plain.geometries).toBe(2);
  expect(backToPlain.geometries).toBe(plain.geometries);
});

test('programs are cached per variant: returning to a mode compiles nothing new', async ({ page }) => {
  // With the vertex estimator a revisit draws the shape-operator fallback while K(n) is being
  // recomputed, or not, depending on how fast the Worker answers: a program more or less.
  // The screen-space estimator has no such fallback, so the count is the cache's alone.
  await openApp(page, 'model=sphere&tessellation=10000&curvatureMethod=shape-operator');
  await waitForStillFrame(page); // its filter program is compiled once, at the first still frame
  // three links a ShaderMaterial once for the canvas and once for a render target (the still
  // frame's; the output colour space differs), so each reading comes after the still frame
  const programs = async (mode: string) => {
    await page.evaluate((m) => window.shading.set({ mode: m as never }), mode);
    await waitForStillFrame(page);
    return page.evaluate(() => window.shading.resources().programs);
  };
  const modes = ['lambert', 'enhanced-gooch', 'curvature', 'normal'];
  for (const mode of modes) await programs(mode);
  const afterFirstVisit = await programs('lambert');
  for (const mode of modes) expect(await programs(mode)).toBe(afterFirstVisit);
});

test('the two sides of a comparison have uniforms of their own but share the program of their variant', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&curvatureMethod=shape-operator&mode=enhanced-blinn-phong');
  await waitForStillFrame(page);
  const alone = await page.evaluate(() => window.shading.resources().programs);
  // the same variant on both sides, the left with another strength: a second material, not a second program
  await page.evaluate(() =>
    window.shading.set({ compare: 'split', compareLeftMode: 'enhanced-blinn-phong', left: { lambdaCurv: 0, lambdaSharp: 0 } }),
  );
  await waitForStillFrame(page);
  expect(await page.evaluate(() => window.shading.resources().programs)).toBe(alone);
  // and each side drew its own values: the left half is the plain style, the right is not
  const split = await snapshotPixels(page);
  await page.evaluate(() => window.shading.set({ compare: 'off', lambdaCurv: 0, lambdaSharp: 0 }));
  const plain = await snapshotPixels(page);
  const divider = Math.round(split.width / 2);
  expect(columnsDifference(split, plain, 0, divider - 1)).toBeLessThanOrEqual(1);
  expect(columnsDifference(split, plain, divider + 1, split.width)).toBeGreaterThan(3);
});

test('dispose() frees what the viewer made on the GPU and draws nothing after', async ({ page }) => {
  await page.goto('./bench.html');
  await page.waitForFunction(() => window.bench !== undefined);
  // a comparison with the Hessian on one side and the difference view: passes and targets exist
  await page.evaluate(() =>
    window.bench.setup(400, 300, { model: 'torus', mode: 'enhanced-blinn-phong', curvatureMethod: 'hessian', compare: 'difference' }),
  );
  const { before, after, framesAfter } = await page.evaluate(() => window.bench.dispose());
  expect(before.geometries).toBeGreaterThan(0);
  expect(before.programs).toBeGreaterThan(0);
  expect(before.textures).toBeGreaterThan(0); // the depth-gradient and difference targets
  expect(after).toEqual({ geometries: 0, textures: 0, programs: 0 });
  expect(framesAfter).toBe(0);
});
