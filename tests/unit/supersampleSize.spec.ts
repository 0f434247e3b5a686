import { test, expect } from '@playwright/test';
import { supersampleSize, MAX_SUPERSAMPLE_PIXELS } from '../../src/render/supersampleSize.ts';

const swiftShader = { maxRenderbufferSize: 8192, maxTextureSize: 8192, maxViewportDims: [8192, 8192] as [number, number] };

test('the still frame is exactly twice the drawing buffer each way while that fits', () => {
  expect(supersampleSize({ width: 800, height: 600 }, swiftShader)).toEqual({ width: 1600, height: 1200 });
  // pixel ratio 2: an 800 x 600 CSS canvas has a 1600 x 1200 buffer, 4x the CSS size each way
  expect(supersampleSize({ width: 1600, height: 1200 }, swiftShader)).toEqual({ width: 3200, height: 2400 });
  expect(supersampleSize({ width: 1920, height: 1080 }, swiftShader)).toEqual({ width: 3840, height: 2160 });
});

test('no still frame (1x stays) when twice the buffer exceeds a GPU limit or the pixel budget', () => {
  expect(supersampleSize({ width: 4097, height: 100 }, swiftShader)).toBeNull(); // 8194 wide
  expect(supersampleSize({ width: 100, height: 2000 }, { ...swiftShader, maxRenderbufferSize: 2048 })).toBeNull(); // depth renderbuffer
  expect(supersampleSize({ width: 2000, height: 100 }, { ...swiftShader, maxTextureSize: 2048 })).toBeNull();
  expect(supersampleSize({ width: 100, height: 2000 }, { ...swiftShader, maxViewportDims: [8192, 2048] })).toBeNull();
  // a pixel-ratio-2 laptop screen, 1280 x 800 CSS: 5120 x 3200 would be 16.4 MP
  expect(5120 * 3200).toBeGreaterThan(MAX_SUPERSAMPLE_PIXELS);
  expect(
    supersampleSize(
      { width: 2560, height: 1600 },
      { ...swiftShader, maxTextureSize: 16384, maxRenderbufferSize: 16384, maxViewportDims: [16384, 16384] },
    ),
  ).toBeNull();
  expect(supersampleSize({ width: 0, height: 600 }, swiftShader)).toBeNull();
});
