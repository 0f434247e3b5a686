/**
 * Entry: starts the geometry Worker on the first model before anything else loads, then
 * the viewer (three.js, UI: src/startApp.ts) beside it. The Worker's weld and smoothing
 * run while the main thread fetches and sets up three.js (issue 14).
 */
import { DEFAULT_SETTINGS } from './settings/presets.ts';
import { settingsFromQuery } from './settings/urlState.ts';
import { curvaturesFor, startGeometryEarly } from './app/earlyStart.ts';
import './style.css';
import { smoothingOf } from './settings/smoothing.ts';

performance.mark('shading: entry'); // the start-up stages (scripts/benchStartup.mjs --stages)
if (typeof WebGL2RenderingContext !== 'undefined') {
  // warnings about the query come once, from the viewer's own reading of it
  const settings = settingsFromQuery(window.location.search, { ...DEFAULT_SETTINGS }, () => {});
  const { model, tessellation, creases, creaseAngle } = settings;
  startGeometryEarly(model, tessellation, smoothingOf(settings), { mode: creases, angleDegrees: creaseAngle }, curvaturesFor(settings)); // as ShadingApp.creaseSetting()
}
void import('./startApp.ts').then(({ start }) => start());
