/**
 * Everything of the viewer beside the canvas: the panel, legend, equations, comparison
 * labels, pixel probe, shortcuts, model loading, exports, the address bar and the offline
 * copy (src/offline/). A chunk of its own that src/startApp.ts loads once the first
 * requested frame is drawn (issue 14: the initial JS is what that frame needs), or at once
 * when the page must load a model from a URL.
 */
import { isHidden, onOpened } from './lilGuiState.ts';
import { settleFolderAnimations } from './folderAnimation.ts';
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { ProbeReading } from '../app/probeReading.ts';
import { figureViewer } from '../export/figureViewer.ts';
import { DEFAULT_SETTINGS, FRAME_VIEW } from '../settings/presets.ts';
import { settingsFromQuery, queryFromSettings, queryWithModelUrl, modelUrlFromQuery, isLegacyQuery } from '../settings/urlState.ts';
import { namesLegacyWidths } from '../app/legacyLink.ts';
import { validatePatch } from '../settings/validateSettings.ts';
import type { ControlPanel } from './ControlPanel.ts';
import { CurvatureLegend } from './CurvatureLegend.ts';
import { CompareOverlay } from './CompareOverlay.ts';
import { ShortcutHelp } from './ShortcutHelp.ts';
import { EquationsPanel } from './EquationsPanel.ts';
import { PixelProbe } from './PixelProbe.ts';
import type { StatusOverlay } from './StatusOverlay.ts';
import { OverlayLayout } from './overlayLayout.ts';
import { OneSheetAtATime } from './narrowScreen.ts';
import { installKeyboardShortcuts } from './keyboardShortcuts.ts';
import { installViewKeys } from './viewKeys.ts';
import { lessonLoader, settingsTheLinkNames } from './lessonLoader.ts';
import { viewDescription, viewLabel } from './viewDescription.ts';
import { ModelLoader } from '../loaders/ModelLoader.ts';
import { ModelInput } from './ModelInput.ts';
import { releaseContextOutOfView } from '../app/embedVisibility.ts';
import { Exporter } from '../export/Exporter.ts';
import { downloadBlob } from '../export/download.ts';
import type { Settings } from '../settings/Settings.ts';

export interface AttachedUi {
  exporter: Exporter;
  /** The pixel probe at a canvas point (window.shading.probe). */
  probe(x: number, y: number): Promise<ProbeReading | null>;
  /** Resolves once an open lesson has caught up with the settings (src/lessons/). */
  lessonsSettled(): Promise<void>;
  /** A drop the page took before the UI was here. */
  dropped(files: File[], uriList: string): void;
}

export function attachUi(
  app: ShadingApp,
  parts: { root: HTMLElement; canvas: HTMLCanvasElement; status: StatusOverlay; initial: Settings; warn: (message: string) => void },
): AttachedUi {
  const { root, canvas, status, initial, warn } = parts;
  // what the app shows now: an API call may have changed it since the start
  const current = app.get();
  const frame = () => void app.set(FRAME_VIEW);
  const layout = new OverlayLayout(root);
  const sheets = new OneSheetAtATime();
  const legend = new CurvatureLegend(layout.bottom);
  const copyLink = () => {
    const startedAt = performance.now();
    navigator.clipboard.writeText(window.location.href).then(
      () => {
        status.resolved('clipboard', startedAt);
        status.showNotice('Link copied: it reproduces this view.');
      },
      () => status.showError(`Could not copy to the clipboard; the link is the page address: ${window.location.href}`, 'clipboard'),
    );
  };
  // Exports carry the same query as the address bar (a downloaded model's URL included).
  const permalinkQuery = (settings: Settings) => queryWithModelUrl(queryFromSettings(settings, DEFAULT_SETTINGS), modelUrl);
  const exporter = new Exporter(app, {
    permalinkQuery,
    link: (query) => `${window.location.origin}${window.location.pathname}${query ? `?${query}` : ''}`,
    modelName: () => loadedModelName,
    modelInLink: () => modelUrl !== null,
    notice: (text) => status.showNotice(text),
    progress: (label, fraction) => status.setProgress(label, fraction),
    figureViewer: (settings) => figureViewer(canvas, settings),
  });
  const saveExport = async (kind: 'image' | 'figure' | 'methods figure', scale: number) => {
    const startedAt = performance.now();
    try {
      const result = kind === 'image' ? await exporter.png(scale) : await exporter.figure(scale, kind === 'figure' ? 'styles' : 'methods');
      downloadBlob(result.blob, result.fileName);
      status.resolved('export', startedAt);
      status.showNotice(`Saved ${result.fileName} (${result.width} × ${result.height} px).`);
    } catch (error) {
      status.showError(`Could not export the ${kind}: ${error instanceof Error ? error.message : String(error)}`, 'export');
    }
  };
  // The panel (and lil-gui with it) is a chunk of its own: an embed without it never loads it.
  const embedded = new URLSearchParams(window.location.search).get('embed') === '1';
  let panel: ControlPanel | null = null;
  let modelInput: ModelInput | null = null;
  const openPanel = async (): Promise<ControlPanel> => {
    if (panel) return panel;
    const { ControlPanel } = await import('./ControlPanel.ts');
    if (panel) return panel;
    const created = new ControlPanel(
      app.get(),
      (patch) => {
        // the built-in model the settings still name, chosen while a file is shown: show it again
        if (patch.model !== undefined && loadedModelName !== null && patch.model === app.get().model) showBuiltinModelAgain();
        else void app.set(validatePatch(patch, warn));
      },
      {
        copyLink,
        savePng: (scale) => saveExport('image', scale),
        saveFigure: (scale) => saveExport('figure', scale),
        saveMethodsFigure: (scale) => saveExport('methods figure', scale),
        toggleEquations: () => equations.toggle(),
        editSide: (side) => equations.showSide(side),
        frame,
      },
    );
    panel = created;
    // on a phone the panel starts folded to its title bar, and gives way to the equations and the probe
    if (sheets.isNarrow) created.gui.close();
    sheets.add({
      onOpen: (listener) => onOpened(created.gui, listener),
      close: () => created.gui.close(),
    });
    modelInput?.addToPanel(created.gui);
    settleFolderAnimations(created.gui);
    if (loadedModelName !== null) created.showLoadedModel(loadedModelName);
    return created;
  };
  if (embedded) {
    root.classList.add('embedded');
    releaseContextOutOfView(app, canvas);
    const toggle = document.createElement('button');
    toggle.type = 'button';
    toggle.className = 'panel-toggle';
    toggle.textContent = '⚙';
    toggle.title = 'Show or hide the controls';
    toggle.setAttribute('aria-label', 'show or hide the controls');
    toggle.addEventListener('click', () => {
      void openPanel().then((opened) => {
        if (toggle.dataset.loaded) opened.gui.show(isHidden(opened.gui));
        toggle.dataset.loaded = '1';
      });
    });
    root.append(toggle);
  }
  legend.update(current);
  const equations = new EquationsPanel(layout.stack, current, { hidden: embedded });
  sheets.add(equations);
  const compare = new CompareOverlay(
    root,
    (splitPosition) => void app.set(validatePatch({ splitPosition: Math.min(0.95, Math.max(0.05, splitPosition)) }, warn)),
  );
  compare.update(current);
  layout.watchLabels([...root.querySelectorAll<HTMLElement>('.compare-label')]);

  // Models from outside: file picker, drop, catalog, ?model=<url>. The URL of a downloaded model stays in the address bar.
  let modelUrl: string | null = null;
  let loadedModelName: string | null = null;
  let builtinModel = initial.model;
  // A new model, mode or comparison is a history entry (back and forward step through
  // them), in a lesson each step; parameter drags and orbiting only rewrite the current entry.
  const entryOf = (s: Settings) =>
    s.lesson !== '' ? { lesson: s.lesson, step: s.lessonStep } : { model: s.model, mode: s.mode, compare: s.compare };
  let lastEntry: Record<string, unknown> = entryOf(initial);
  let restoringFromHistory = false;
  const writeUrl = (settings = app.get()) => {
    const query = permalinkQuery(settings);
    const entry: Record<string, unknown> = entryOf(settings);
    const address = query ? `?${query}` : window.location.pathname;
    const newEntry = !restoringFromHistory && Object.keys({ ...entry, ...lastEntry }).some((key) => entry[key] !== lastEntry[key]);
    if (newEntry) history.pushState(null, '', address);
    else history.replaceState(null, '', address);
    lastEntry = entry;
    restoringFromHistory = false;
  };
  window.addEventListener('popstate', () => {
    restoringFromHistory = true;
    void app.set(settingsFromQuery(window.location.search, { ...DEFAULT_SETTINGS }, warn));
  });
  const forgetLoadedModel = () => {
    loader.cancel();
    modelUrl = null;
    loadedModelName = null;
    modelInput?.clear();
    panel?.showLoadedModel(null);
    describeView();
  };
  const showBuiltinModelAgain = () => {
    forgetLoadedModel();
    writeUrl();
    void app.showBuiltinModel();
  };
  const loader = new ModelLoader(app, {
    progress: (label, fraction) => status.setProgress(label, fraction),
    error: (message) => status.showError(message, 'model'),
    loaded: (model) => {
      modelUrl = model.url;
      loadedModelName = model.name;
      modelInput?.setLoaded(model);
      panel?.showLoadedModel(model.name);
      describeView();
      writeUrl();
    },
    busy: (name) => modelInput?.setBusy(name),
  });
  // the panel arrives later (openPanel adds the model controls to it)
  modelInput = new ModelInput(root, null, {
    loadFile: (file, siblings) => void loader.loadFile(file, siblings),
    loadUrl: (url) => void loader.loadUrl(url),
    problem: (message) => status.showError(message, 'model'),
  });
  layout.bottom.append(modelInput.statusLine);
  status.dockProgressIn(layout.bottom);
  const queryModelUrl = modelUrlFromQuery(window.location.search);
  if (queryModelUrl !== null) void loader.loadUrl(queryModelUrl);

  // the canvas's text alternative follows the model, the mode and the view
  const description = document.getElementById('view-description');
  const describeView = (settings = app.get()) => {
    canvas.setAttribute('aria-label', viewLabel(settings, loadedModelName));
    if (description) description.textContent = viewDescription(settings, loadedModelName);
  };
  let urlTimer = 0;
  const onSettingsChanged = (settings: Settings, fromView: boolean) => {
    if (settings.model !== builtinModel) {
      // A built-in model was chosen: it replaces (and cancels) any loaded one.
      builtinModel = settings.model;
      forgetLoadedModel();
    }
    legend.update(settings);
    describeView(settings);
    if (!fromView) equations.update(settings); // the equations do not depend on the camera
    compare.update(settings);
    panel?.update(settings);
    // Orbiting fires many changes; write the URL once it settles.
    window.clearTimeout(urlTimer);
    urlTimer = window.setTimeout(() => writeUrl(settings), fromView ? 250 : 0);
  };
  app.on('settingsChanged', onSettingsChanged);
  describeView();
  // changes made before this module arrived reach the address bar now
  if (JSON.stringify(current) !== JSON.stringify(initial)) onSettingsChanged(current, false);
  // a link of an older format without widths to convert (legacyLink.ts) is rewritten now
  else if (isLegacyQuery(window.location.search) && !namesLegacyWidths(window.location.search)) writeUrl();

  installKeyboardShortcuts(
    window,
    () => app.get().mode,
    (mode) => void app.set({ mode }),
    { toggleEquations: () => equations.toggle(), frame },
  );
  new ShortcutHelp(document.body); // above the panel, which lil-gui places in <body>
  const pixelProbe = new PixelProbe(
    root,
    canvas,
    (x, y) => app.probe(x, y),
    () => app.get(),
    layout.stack,
  );
  sheets.add(pixelProbe);
  installViewKeys(canvas, {
    get: () => app.get(),
    set: (patch) => void app.set(validatePatch(patch, warn)),
    probe: { place: () => pixelProbe.place(), moveBy: (dx, dy) => pixelProbe.moveBy(dx, dy) },
  });
  app.on('settingsChanged', () => pixelProbe.refresh());
  if (!embedded) void openPanel();
  // the offline copy (issue 26), once the first requested frame is drawn; only a build has sw.js
  if (import.meta.env.PROD)
    void app
      .ready()
      .then(() => import('../offline/registerServiceWorker.ts').then(({ registerServiceWorker }) => registerServiceWorker(status)));
  const lessons = lessonLoader(
    {
      app,
      root,
      stack: layout.stack,
      canvas,
      status,
      equations,
      panel: () => (embedded ? Promise.resolve(panel) : openPanel()),
      probe: { at: (x, y) => void pixelProbe.probeAt(x, y), hide: () => pixelProbe.hide() },
      navigation: new URLSearchParams(window.location.search).get('lessonNav') !== '0',
    },
    settingsTheLinkNames(window.location.search),
    (message) => status.showError(message, 'lesson'),
  );
  app.on('settingsChanged', (settings) => lessons.follow(settings));
  lessons.follow(app.get());
  return {
    exporter,
    probe: (x, y) => pixelProbe.probeAt(x, y),
    lessonsSettled: () => lessons.settled(),
    dropped: (files, uriList) => modelInput?.dropped(files, uriList),
  };
}
