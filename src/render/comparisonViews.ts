/**
 * Where each side of a comparison is drawn, in CSS pixels: the columns it covers and its
 * viewport (the whole canvas in the plain, split and difference views, its own half side by side).
 */
import type { Settings } from '../settings/Settings.ts';
import type { CompareSide } from '../settings/compareSides.ts';

export interface SideView {
  side: CompareSide;
  x0: number;
  x1: number;
  viewport: [number, number, number, number];
}

export function comparisonViews(settings: Pick<Settings, 'compare' | 'splitPosition'>, width: number, height: number): SideView[] {
  const layout = settings.compare;
  if (layout === 'off' || layout === 'difference') return [{ side: 'right', x0: 0, x1: width, viewport: [0, 0, width, height] }];
  const split = layout === 'split';
  const divider = Math.round(width * (split ? settings.splitPosition : 0.5));
  return [
    { side: 'left', x0: 0, x1: divider, viewport: split ? [0, 0, width, height] : [0, 0, divider, height] },
    { side: 'right', x0: divider, x1: width, viewport: split ? [0, 0, width, height] : [divider, 0, width - divider, height] },
  ];
}
