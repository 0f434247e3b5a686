// The tests' evaluate (scripts/settledEvaluate.mjs) answers as Playwright's would.
import { test, expect } from './support/test.ts';

test('evaluate keeps its answers: values, rejections with their message, sync throws, arguments', async ({ page }) => {
  await page.goto('./?model=sphere');
  const later = <T>(value: T, ms: number) => page.evaluate(([v, t]) => new Promise((r) => setTimeout(() => r(v), t)), [value, ms] as const);
  expect(await later({ a: 1, b: [1, 2], c: 'x' }, 300)).toEqual({ a: 1, b: [1, 2], c: 'x' });
  expect(await page.evaluate(() => new Promise((r) => setTimeout(() => r([NaN, -0, undefined, Infinity]), 50)))).toEqual([
    NaN,
    -0,
    undefined,
    Infinity,
  ]);
  await expect(page.evaluate(() => Promise.reject(new Error('rejected here')))).rejects.toThrow(/rejected here/);
  await expect(
    page.evaluate(() => {
      throw new Error('thrown here');
    }),
  ).rejects.toThrow(/thrown here/);
  expect(await page.evaluate((x) => x * 2, 21)).toBe(42);
  expect(await page.evaluate(async (x) => x * 2, 21)).toBe(42);
  // answers run side by side and each comes back to its own caller
  expect(await Promise.all([later('slow', 400), later('fast', 10)])).toEqual(['slow', 'fast']);
  // the page keeps no answer once it was read
  expect(
    await page.evaluate(() => (globalThis as { __settledEvaluate?: { answers: Map<number, unknown> } }).__settledEvaluate?.answers.size),
  ).toBe(0);
});
