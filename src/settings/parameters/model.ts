/** The panel's first folder: the mode, the model and how it is prepared. */
import { MODE_IDS } from '../modes.ts';
import { TEST_SURFACE_IDS } from '../../models/curvatureTestSurfaces.ts';
import { CREASE_MODES } from '../../geometry/creaseChoice.ts';
import { choice, num } from '../parameterSpec.ts';

export const MODEL_IDS = ['bumpy', 'bunny', ...TEST_SURFACE_IDS] as const;

/** The model's axis that points up on screen; "y" is +Y (glTF's convention), "-z" is -Z. */
export const UP_AXES = ['y', '-y', 'z', '-z', 'x', '-x'] as const;

export const MODEL_PARAMETERS = {
  mode: choice('Model', 'mode', MODE_IDS, { default: 'enhanced-blinn-phong' }),
  model: choice('Model', 'model', MODEL_IDS, { default: 'bumpy' }),
  tessellation: num('Model', 'tessellation', 200, 1_000_000, 100, { default: 40_000, unit: 'triangles' }),
  // Measured (docs/creases.md): at 60 degrees 'auto' splits fandisk and no scan or built-in model.
  creases: choice('Model', 'hard edges', CREASE_MODES, { default: 'auto' }),
  creaseAngle: num('Model', 'crease angle', 1, 179, 1, { default: 60, unit: 'degrees' }),
  modelScale: num('Model', 'model scale', 1e-6, 1e6, 0.001, { default: 1 }),
  upAxis: choice('Model', 'up axis', UP_AXES, { default: 'y' }),
} as const;
