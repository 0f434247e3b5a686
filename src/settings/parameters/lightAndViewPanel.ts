/** Tooltips of the light and view; the light acts on the lit styles only. */
import type { PanelDeclarations, SideView } from '../parameterPanel.ts';
import type { LIGHT_AND_VIEW_PARAMETERS } from './lightAndView.ts';

const lit = (side: SideView): boolean => side.style.lit;

export const LIGHT_AND_VIEW_PANEL: PanelDeclarations<typeof LIGHT_AND_VIEW_PARAMETERS> = {
  lightAzimuth: {
    help: 'Light direction around the vertical axis, degrees.',
    actsOn: lit,
  },
  lightElevation: {
    help: 'Light direction above the horizontal, degrees.',
    actsOn: lit,
  },
  lightFollowsCamera: {
    help: 'Azimuth and elevation are relative to the view direction, so the light turns with the camera.',
    actsOn: lit,
  },
  cameraAzimuth: {
    help: 'Camera position around the vertical axis through the model centre, degrees (orbit with the mouse).',
  },
  cameraElevation: {
    help: 'Camera position above the horizontal, degrees.',
  },
  cameraDistance: {
    help: 'Camera distance from the model centre, in model radii (scroll to zoom).',
  },
  background: {
    help: 'Colour behind the model (not shaded; also what the difference view compares there).',
  },
};
