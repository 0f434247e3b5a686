/**
 * The style folders' declarations (mode.ts), which the first frame needs; their texts are texts.ts's.
 * Written by scripts/modeIndex.mjs from src/modes/folders.txt (the style folders, one a line,
 * in the modes' order): do not edit; a new style is its folder and its line there
 * (docs/adding-a-mode.md).
 */
import { LAMBERT } from './lambert/mode.ts';
import { BLINN_PHONG } from './blinn-phong/mode.ts';
import { TOON } from './toon/mode.ts';
import { GOOCH } from './gooch/mode.ts';
import { NORMAL_VIEW } from './normal-view/mode.ts';
import { CURVATURE_VIEW } from './curvature-view/mode.ts';
import { MASK_VIEW } from './mask-view/mode.ts';
import { RADIANCE_SCALING } from './radiance-scaling/mode.ts';
import { SCREEN_SPACE_CAVITY } from './screen-space-cavity/mode.ts';
import { EXAGGERATED_SHADING } from './exaggerated-shading/mode.ts';
import { MATCAP } from './matcap/mode.ts';

export const STYLES = [
  LAMBERT,
  BLINN_PHONG,
  TOON,
  GOOCH,
  NORMAL_VIEW,
  CURVATURE_VIEW,
  MASK_VIEW,
  RADIANCE_SCALING,
  SCREEN_SPACE_CAVITY,
  EXAGGERATED_SHADING,
  MATCAP,
] as const;
