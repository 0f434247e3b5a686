/**
 * Frame timing where the context has no EXT_disjoint_timer_query_webgl2 (Firefox and WebKit
 * here, docs/engines.md): a wall clock around each draw, closed by a 1-pixel readPixels.
 */
import { test, expect } from '@playwright/test';
import { timeFrames } from '../../src/report/frameTiming.ts';

/** A stand-in context that logs the calls timeFrames makes; `timer` is what getExtension gives. */
function fakeContext(timer: object | null) {
  const calls: string[] = [];
  let queries = 0;
  const gl = {
    RGBA: 0x1908,
    UNSIGNED_BYTE: 0x1401,
    QUERY_RESULT_AVAILABLE: 0x8867,
    QUERY_RESULT: 0x8866,
    getExtension: (name: string) => (calls.push(`getExtension ${name}`), timer),
    readPixels: (_x: number, _y: number, width: number, height: number) => calls.push(`readPixels ${width}x${height}`),
    createQuery: () => ({ id: queries++ }),
    beginQuery: () => calls.push('beginQuery'),
    endQuery: () => calls.push('endQuery'),
    deleteQuery: () => undefined,
    getQueryParameter: (_query: object, parameter: number) => (parameter === 0x8867 ? true : 2e6),
    getParameter: () => false,
  };
  return { gl: gl as unknown as WebGL2RenderingContext, calls };
}

test('without the timer query: each draw is timed by the wall clock up to a 1-pixel readPixels', async () => {
  const { gl, calls } = fakeContext(null);
  const timing = await timeFrames(gl, () => calls.push('draw'), 5);
  expect(timing.method).toBe('readpixels-wall-clock');
  expect(timing.frames).toBe(5);
  expect(timing.medianMilliseconds).toBeGreaterThanOrEqual(0);
  // the warm-up draw, then each timed draw waits for the GPU through a 1x1 read
  expect(calls).toEqual(['getExtension EXT_disjoint_timer_query_webgl2', ...Array(6).fill(['draw', 'readPixels 1x1']).flat()]);
  expect(calls).not.toContain('beginQuery');
});

test('with the timer query: the GPU times each draw', async () => {
  const { gl, calls } = fakeContext({ TIME_ELAPSED_EXT: 0x88bf, GPU_DISJOINT_EXT: 0x8fbb });
  const timing = await timeFrames(gl, () => calls.push('draw'), 5);
  expect(timing).toEqual({ medianMilliseconds: 2, frames: 5, method: 'gpu-timer-query' });
  expect(calls.filter((call) => call === 'beginQuery')).toHaveLength(5);
});
