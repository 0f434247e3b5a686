/** The model folder's tooltips; tessellation acts on the generated shapes only, the crease angle where hard edges are kept. */
import { TEST_SURFACE_IDS } from '../../models/curvatureTestSurfaces.ts';
import type { PanelDeclarations } from '../parameterPanel.ts';
import type { MODEL_PARAMETERS } from './model.ts';

const GENERATED_MODELS: ReadonlySet<string> = new Set(TEST_SURFACE_IDS);

export const MODEL_PANEL: PanelDeclarations<typeof MODEL_PARAMETERS> = {
  mode: {
    help: 'Shading style or diagnostic view (keys 0-9 and L, M for the unsharp mask, A for the MatCap; R, C and X for the peer methods).',
  },
  model: {
    help: 'Built-in model. "bumpy" has fine bumps, concavities and convexities at several scales; the others after "bunny" are analytic test shapes with closed-form curvature.',
  },
  tessellation: {
    help: 'Target triangle count of the analytic shapes (sphere, capsule, torus, ellipsoid, saddle, wave).',
    shownWhen: (settings, context) => !context.loadedFile && GENERATED_MODELS.has(settings.model),
  },
  creases: {
    help: 'Keeps the sharp edges of machined parts hard: where two faces meet at more than the crease angle, the normals (and their smoothed version) are not averaged across the edge, so the shading steps there and the enhancement does not blur it. auto: only on parts whose sharp edges stand apart from the rest of the surface (a CAD part such as fandisk), never on scans, whose sharp edges are noise; on: at every edge sharper than the crease angle; off: every edge is smoothed over. Changing it prepares the model again.',
  },
  creaseAngle: {
    help: "How sharp an edge must be to stay hard: the angle between the two faces' normals, 0 where the surface is flat, 90 at the edge of a cube. Used when hard edges is auto or on.",
    shownWhen: (settings) => settings.creases !== 'off',
  },
  modelScale: {
    help: 'Multiplies the model size. Every parameter is in model-relative units, so the picture must not change.',
  },
  upAxis: {
    help: "Which axis of the model points up: y (+Y, glTF's and most formats' convention), z for scans and CAD parts stored Z-up, a minus sign for the opposite direction. The model is rotated; its mesh data stay as loaded.",
  },
};
