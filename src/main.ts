/** Start-up: read the URL into Settings, build the viewer, attach the UI and the API. */
import { ShadingApp } from './app/ShadingApp.ts';
import { DEFAULT_SETTINGS } from './settings/presets.ts';
import { settingsFromQuery, queryFromSettings } from './settings/urlState.ts';
import { validatePatch } from './settings/validateSettings.ts';
import { ControlPanel } from './ui/ControlPanel.ts';
import { CurvatureLegend } from './ui/CurvatureLegend.ts';
import { StatusOverlay } from './ui/StatusOverlay.ts';
import { installKeyboardShortcuts } from './ui/keyboardShortcuts.ts';
import { createAutomationApi } from './api/automationApi.ts';
import { checkWebGL2 } from './app/checkWebGL2.ts';
import './style.css';

const warn = (message: string) => console.warn(`[shading] ${message}`);

function start(): void {
  const root = document.getElementById('app');
  const canvas = document.getElementById('viewport');
  if (!(root instanceof HTMLElement) || !(canvas instanceof HTMLCanvasElement)) throw new Error('index.html lacks #app or #viewport');
  const status = new StatusOverlay(root);

  const problem = checkWebGL2();
  if (problem) {
    root.classList.add('unsupported');
    status.showError(problem);
    return;
  }

  const initial = settingsFromQuery(window.location.search, { ...DEFAULT_SETTINGS }, warn);
  const app = new ShadingApp(canvas, initial);
  const legend = new CurvatureLegend(root);
  const panel = new ControlPanel(initial, (patch) => void app.set(validatePatch(patch, warn)));
  legend.update(initial);

  let urlTimer = 0;
  app.on('settingsChanged', (settings, fromView) => {
    legend.update(settings);
    panel.update(settings);
    // Orbiting fires many changes; write the URL once it settles.
    window.clearTimeout(urlTimer);
    urlTimer = window.setTimeout(() => {
      const query = queryFromSettings(settings, DEFAULT_SETTINGS);
      history.replaceState(null, '', query ? `?${query}` : window.location.pathname);
    }, fromView ? 250 : 0);
  });
  app.on('progress', (label, fraction) => status.setProgress(label, fraction));
  app.on('error', (message) => status.showError(message));

  installKeyboardShortcuts(window, () => app.get().mode, (mode) => void app.set({ mode }));
  window.shading = createAutomationApi(app, warn);
}

start();
