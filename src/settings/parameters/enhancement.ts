/** The paper's enhancement, shared by its styles: n_s and n' (Eqs. 5-6), the curvature and G (Eqs. 7-8). */
import { choice, flag, num } from '../parameterSpec.ts';

export const CURVATURE_METHODS = ['vertex', 'shape-operator', 'hessian', 'vertex-exact', 'seed'] as const;
export const REFLECTANCE_SCALING_SCOPES = ['all-styles', 'blinn-phong-only'] as const;

const side = { perSide: true } as const;

export const ENHANCEMENT_PARAMETERS = {
  sigma: num('Enhancement', 'sigma', 0, 10, 0.05, { default: 4.8, seed: 0, unit: '% of model radius', uniform: 'none', ...side }),
  detailSigma: num('Enhancement', 'detail floor', 0, 5, 0.05, {
    default: 1.75,
    seed: 0,
    unit: '% radius',
    uniform: 'none',
    ...side,
  }),
  lambdaSharp: num('Enhancement', 'lambda sharpen', -1, 8, 0.05, { default: 2, seed: 1.1, ...side }),
  lambdaCurv: num('Enhancement', 'lambda curvature', 0, 4, 0.005, { default: 0.08, seed: 1.1, ...side }),
  linkLambdas: flag('Enhancement', 'one lambda for both', { default: false, seed: true, ...side }),
  alpha: num('Enhancement', 'alpha', 0.1, 6, 0.05, { default: 2, seed: 2, ...side }),
  curvatureMethod: choice('Enhancement', 'curvature method', CURVATURE_METHODS, { default: 'vertex', seed: 'seed', ...side }),
  hessianForeshortening: num('Enhancement', 'hessian foreshortening f', 0, 1, 0.05, { default: 0, ...side }),
  curvatureRange: num('Enhancement', 'curvature view range', 0.1, 200, 0.1, { default: 10, seed: 1, ...side }),
  reflectanceScaling: choice('Enhancement', 'G applies to', REFLECTANCE_SCALING_SCOPES, {
    default: 'all-styles',
    seed: 'blinn-phong-only',
    ...side,
  }),
} as const;
