import { test, expect } from '@playwright/test';
import { openApp } from './support/appPage.ts';

type Resources = { geometries: number; textures: number; programs: number; attributes: string[]; depthGradientPass: boolean };

test('data exist only while a mode needs them: smoothed normals, vertex curvature, the Hessian target', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000&mode=blinn-phong');
  const at = async (patch: Record<string, unknown>): Promise<Resources> =>
    page.evaluate(async (p) => {
      await window.shading.set(p);
      return window.shading.resources();
    }, patch);

  const plain = await at({});
  expect(plain.attributes).toEqual(['normal', 'position']);
  expect(plain.depthGradientPass).toBe(false);

  // the default vertex estimator: K(n) and K(n_s) beside n_s
  const sharpened = await at({ mode: 'enhanced-blinn-phong' });
  expect(sharpened.attributes).toEqual(['normal', 'position', 'sharpeningCurvature', 'smoothNormal', 'vertexCurvature']);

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
  // one geometry on the GPU at a time: replaced ones are disposed
  expect(backToPlain.geometries).toBe(1);
});

test('programs are cached per variant: returning to a mode compiles nothing new', async ({ page }) => {
  await openApp(page, 'model=sphere&tessellation=10000');
  const programs = async (mode: string) =>
    page.evaluate(async (m) => {
      await window.shading.set({ mode: m as never });
      return window.shading.resources().programs;
    }, mode);
  const modes = ['lambert', 'enhanced-gooch', 'curvature', 'normal'];
  for (const mode of modes) await programs(mode);
  const afterFirstVisit = await programs('lambert');
  for (const mode of modes) expect(await programs(mode)).toBe(afterFirstVisit);
});
