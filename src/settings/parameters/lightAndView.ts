/** The light and the camera, shared by both sides of a comparison, and the background. */
import { color, flag, num } from '../parameterSpec.ts';

export const LIGHT_AND_VIEW_PARAMETERS = {
  // Light from the seed's point light at (5, 10, 10), as a direction relative to the view.
  lightAzimuth: num('Light & view', 'light azimuth', -180, 180, 1, { default: 27, fromSeed: true }),
  lightElevation: num('Light & view', 'light elevation', -90, 90, 1, { default: 42, fromSeed: true }),
  lightFollowsCamera: flag('Light & view', 'light follows camera', { default: true, seed: false }),
  cameraAzimuth: num('Light & view', 'camera azimuth', -180, 180, 0.1, { default: 0 }),
  cameraElevation: num('Light & view', 'camera elevation', -89, 89, 0.1, { default: 0 }),
  cameraDistance: num('Light & view', 'camera distance', 1.05, 100, 0.01, { default: 3.6 }),
  background: color('Light & view', 'background', { default: '#4275fa', fromSeed: true }),
} as const;
