/**
 * The shading styles, one folder each, in the seed's order, then the peer methods users
 * compare the paper with (docs/methods-compared.md). Adding a style is a folder and its line
 * here (and one in texts.ts for its texts): docs/adding-a-mode.md.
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
