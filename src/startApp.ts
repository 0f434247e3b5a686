/**
 * The viewer's start (after src/main.ts started the geometry): read the URL into Settings,
 * build the viewer and the API. The rest of the page (panel, overlays, model loading,
 * exports: src/ui/attachUi.ts) is a chunk loaded once the first requested frame is drawn,
 * so that the initial JS is what that frame needs (issue 14).
 */
import { ShadingApp } from './app/ShadingApp.ts';
import { DEFAULT_SETTINGS } from './settings/presets.ts';
import { settingsFromQuery, modelUrlFromQuery, isLegacyQuery } from './settings/urlState.ts';
import { StatusOverlay } from './ui/StatusOverlay.ts';
import { createAutomationApi } from './api/automationApi.ts';
import { openViewerContext } from './app/checkWebGL2.ts';
import type { AttachedUi } from './ui/attachUi.ts';

const warn = (message: string) => console.warn(`[shading] ${message}`);

export function start(): void {
  performance.mark('shading: viewer module');
  const root = document.getElementById('app');
  const canvas = document.getElementById('viewport');
  if (!(root instanceof HTMLElement) || !(canvas instanceof HTMLCanvasElement)) throw new Error('index.html lacks #app or #viewport');
  const status = new StatusOverlay(root);

  const opened = openViewerContext(canvas);
  if ('problem' in opened) {
    root.classList.add('unsupported');
    status.showError(opened.problem);
    return;
  }

  const initial = settingsFromQuery(window.location.search, { ...DEFAULT_SETTINGS }, warn);
  const app = new ShadingApp(canvas, initial, opened.context);
  const search = window.location.search;
  if (isLegacyQuery(search))
    app.convertLegacyLink(import('./app/legacyLink.ts').then(({ LegacyLinkConversion }) => new LegacyLinkConversion(search, warn)));
  performance.mark('shading: viewer built');
  app.on('progress', (label, fraction) => status.setProgress(label, fraction));
  app.on('error', (message, topic) => status.showError(message, topic));
  app.on('resolved', (topic, startedAt) => status.resolved(topic, startedAt));

  let ui: Promise<AttachedUi> | null = null;
  let attached = false;
  const loadUi = () =>
    (ui ??= import('./ui/attachUi.ts').then(({ attachUi }) => {
      attached = true;
      return attachUi(app, { root, canvas, status, initial, warn });
    }));
  // a file dropped before the UI is here: not opened by the browser, handed to the UI
  const earlyDrop = (event: DragEvent) => {
    if (attached) return;
    event.preventDefault();
    if (event.type !== 'drop') return void loadUi();
    const files = Array.from(event.dataTransfer?.files ?? []);
    const uriList = event.dataTransfer?.getData('text/uri-list') ?? '';
    void loadUi().then((loaded) => loaded.dropped(files, uriList));
  };
  for (const type of ['dragenter', 'dragover', 'drop'] as const) window.addEventListener(type, earlyDrop);
  // a lesson is the UI's: waited for only while one is named (or the UI is here to close it)
  const lessons = () => (app.get().lesson === '' && !attached ? Promise.resolve() : loadUi().then((loaded) => loaded.lessonsSettled()));
  window.shading = createAutomationApi(app, warn, loadUi, lessons);
  // a host page talks to an embed over postMessage from the start; a page of its own has no host
  const framed = window.parent !== window;
  const messaging = () =>
    import('./api/embedMessaging.ts').then(({ embedAccessFromQuery, installEmbedMessaging }) =>
      installEmbedMessaging(window.shading, embedAccessFromQuery(window.location.search, window.location.origin), {
        onError: (listener) => app.on('error', listener),
      }),
    );
  if (framed) void messaging();
  // a model named by URL is loaded by the UI's loader, a lesson opened by the UI: at once; else after the first frame
  if (modelUrlFromQuery(window.location.search) !== null || initial.lesson !== '') void loadUi();
  void app.ready().then(() =>
    window.setTimeout(() => {
      void loadUi();
      if (!framed) void messaging();
    }, 0),
  );
}
