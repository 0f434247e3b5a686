/**
 * The style folders' texts (texts.ts: source, tooltips, when each parameter acts), apart from
 * index.ts because the viewer's first download carries no texts: only the panel and the docs
 * import this (issue 14).
 * Written by scripts/modeIndex.mjs from src/modes/folders.txt (the style folders, one a line,
 * in the modes' order): do not edit; a new style is its folder and its line there
 * (docs/adding-a-mode.md).
 */
import { LAMBERT_TEXTS } from './lambert/texts.ts';
import { BLINN_PHONG_TEXTS } from './blinn-phong/texts.ts';
import { TOON_TEXTS } from './toon/texts.ts';
import { GOOCH_TEXTS } from './gooch/texts.ts';
import { NORMAL_VIEW_TEXTS } from './normal-view/texts.ts';
import { CURVATURE_VIEW_TEXTS } from './curvature-view/texts.ts';
import { MASK_VIEW_TEXTS } from './mask-view/texts.ts';
import { RADIANCE_SCALING_TEXTS } from './radiance-scaling/texts.ts';
import { SCREEN_SPACE_CAVITY_TEXTS } from './screen-space-cavity/texts.ts';
import { EXAGGERATED_SHADING_TEXTS } from './exaggerated-shading/texts.ts';
import { MATCAP_TEXTS } from './matcap/texts.ts';

export const STYLE_TEXTS = [
  LAMBERT_TEXTS,
  BLINN_PHONG_TEXTS,
  TOON_TEXTS,
  GOOCH_TEXTS,
  NORMAL_VIEW_TEXTS,
  CURVATURE_VIEW_TEXTS,
  MASK_VIEW_TEXTS,
  RADIANCE_SCALING_TEXTS,
  SCREEN_SPACE_CAVITY_TEXTS,
  EXAGGERATED_SHADING_TEXTS,
  MATCAP_TEXTS,
] as const;
