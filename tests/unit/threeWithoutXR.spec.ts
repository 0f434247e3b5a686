/** three.js without WebXR at build time (scripts/vite/threeWithoutXR.ts). */
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { parseAst } from 'vite';
import { withoutXR } from '../../scripts/vite/threeWithoutXR.ts';

const threeModule = readFileSync(new URL('../../node_modules/three/build/three.module.js', import.meta.url), 'utf8');
type Body = Parameters<typeof withoutXR>[1];
const bodyOf = (code: string) => (parseAst(code) as unknown as { body: Body }).body;

test("the installed three.js's WebXRManager becomes a manager that never presents, and the module still parses", () => {
  const built = withoutXR(threeModule, bodyOf(threeModule));
  expect(built.length).toBeLessThan(threeModule.length - 20_000);
  expect(built).not.toContain('requestReferenceSpace');
  expect(built).toContain('const xr = new WebXRManager( _this, _gl );');
  expect(() => parseAst(built)).not.toThrow();
});

test('the stand-in answers what the renderer reads as WebXR does without a session, and refuses a session by name', async () => {
  class EventDispatcher {}
  const { NO_XR_MANAGER } = await import('../../scripts/vite/threeWithoutXR.ts');
  const WebXRManager = new Function('EventDispatcher', `${NO_XR_MANAGER}\nreturn WebXRManager;`)(EventDispatcher);
  const xr = new WebXRManager();
  expect([xr.enabled, xr.isPresenting, xr.cameraAutoUpdate]).toEqual([false, false, true]);
  expect(xr.getSession()).toBeNull();
  expect(xr.getEnvironmentBlendMode()).toBeUndefined();
  expect(xr.hasDepthSensing()).toBe(false);
  await expect(xr.setSession({})).rejects.toThrow(/WebXR is left out/);
});

test('a three.js whose manager lost a member the stand-in keeps is refused, not silently changed', () => {
  const changed = threeModule.replace('this.getEnvironmentBlendMode = function', 'this.environmentBlendModeOf = function');
  expect(() => withoutXR(changed, bodyOf(changed))).toThrow(/getEnvironmentBlendMode/);
});
