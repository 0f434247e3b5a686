/**
 * Builds three.js's WebGLRenderer without WebXR, which this app never starts (leave out what
 * the scene does not need: ~4 kB gzip of the initial JS). The renderer makes a WebXRManager
 * in its constructor and reads a few of its fields on every frame, so the bundler keeps the
 * whole manager, its controllers, hands and depth sensing. Here the class becomes a manager
 * that is never presenting: the fields and methods the renderer reads, with XR's own
 * answers when no session is running, and setSession refused with a message. A three.js
 * whose file no longer has this shape is left unchanged, with a warning.
 */
import type { Plugin } from 'vite';

interface Node {
  type: string;
  start: number;
  end: number;
  [key: string]: unknown;
}

/** What WebGLRenderer and WebGLBackground read of renderer.xr, as they are with no XR session. */
export const NO_XR_MANAGER = `class WebXRManager extends EventDispatcher {
  constructor() {
    super();
    this.cameraAutoUpdate = true;
    this.enabled = false;
    this.isPresenting = false;
    this.getSession = () => null;
    this.setSession = async () => {
      throw new Error('WebXR is left out of this build of three.js (scripts/vite/threeWithoutXR.ts)');
    };
    this.getEnvironmentBlendMode = () => undefined;
    this.hasDepthSensing = () => false;
    this.getDepthSensingMesh = () => null;
    this.setAnimationLoop = () => {};
    this.dispose = () => {};
  }
}`;

/** The members of the real manager that NO_XR_MANAGER keeps: a three.js without one of them has changed. */
const KEPT_MEMBERS = [
  'cameraAutoUpdate',
  'enabled',
  'isPresenting',
  'getSession',
  'setSession',
  'getEnvironmentBlendMode',
  'hasDepthSensing',
  'getDepthSensingMesh',
  'setAnimationLoop',
  'dispose',
];

export function withoutXR(code: string, body: Node[]): string {
  const manager = body.find((s) => s.type === 'ClassDeclaration' && (s.id as Node | null)?.name === 'WebXRManager');
  if (!manager) throw new Error('no class WebXRManager');
  const text = code.slice(manager.start, manager.end);
  const missing = KEPT_MEMBERS.filter((member) => !text.includes(`this.${member} =`));
  if (missing.length > 0) throw new Error(`WebXRManager has no ${missing.join(', ')}`);
  return code.slice(0, manager.start) + NO_XR_MANAGER + code.slice(manager.end);
}

export function threeWithoutXR(): Plugin {
  return {
    name: 'shading:three-without-xr',
    apply: 'build',
    transform(code, id) {
      if (!/[\\/]three[\\/]build[\\/]three\.module\.js$/.test(id)) return null;
      try {
        return { code: withoutXR(code, (this.parse(code) as unknown as { body: Node[] }).body), map: null };
      } catch (problem) {
        this.warn(`three.module.js left unchanged: ${(problem as Error).message}`);
        return null;
      }
    },
  };
}
