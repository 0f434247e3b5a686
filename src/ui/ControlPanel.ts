/**
 * The lil-gui panel, generated from SETTINGS_SCHEMA: one controller per setting, with
 * the schema's help text as its tooltip. It edits a copy and sends each change to the app.
 * "edit side" points the shading parameters at the left side of a comparison: they then
 * show and write `left`, the left side's own values.
 */
import { isHidden } from './lilGuiState.ts';
import GUI, { type Controller } from 'lil-gui';
import {
  SETTINGS_SCHEMA,
  SETTING_KEYS,
  SIDE_PARAMETER_KEYS,
  type ParameterKey,
  type Settings,
  type SideParameterKey,
} from '../settings/Settings.ts';
import { sideSettings, type CompareSide } from '../settings/compareSides.ts';
import { MODES } from '../settings/modes.ts';
import { PRESETS } from '../settings/presets.ts';
import { SETTINGS_HELP } from '../settings/settingsHelp.ts';
import { EXPORT_SCALES, type ExportScale } from '../export/captureSize.ts';
import { applicability } from '../settings/applicability.ts';

export interface PanelActions {
  copyLink?: () => void;
  /** Saves the view as a PNG at the scale; resolves when done (the button is disabled meanwhile). */
  savePng?: (scale: ExportScale) => Promise<void>;
  saveFigure?: (scale: ExportScale) => Promise<void>;
  saveMethodsFigure?: (scale: ExportScale) => Promise<void>;
  /** Shows or hides the equations panel. */
  toggleEquations?: () => void;
  /** "edit side" changed: the equations show that side's values. */
  editSide?: (side: CompareSide) => void;
  /** Views the model from a 3/4 angle (FRAME_VIEW). */
  frame?: () => void;
}

/** The model control's value while a loaded file is shown: it is not a setting, so it never leaves the panel. */
const LOADED_FILE = '(loaded file)';

const SIDE_KEYS: ReadonlySet<string> = new Set<SideParameterKey>(SIDE_PARAMETER_KEYS);
const SIDE_FOLDERS = [...new Set(SIDE_PARAMETER_KEYS.map((key) => SETTINGS_SCHEMA[key].folder))];

export class ControlPanel {
  readonly gui: GUI;
  private readonly values: Settings;
  private readonly controllers = new Map<ParameterKey, Controller>();
  private readonly folders = new Map<string, GUI>();
  private readonly editing: { side: CompareSide } = { side: 'right' };
  private latest: Settings;
  private loadedModelName: string | null = null;
  /** The comparison's own controls (edit side, left = right): shown only while comparing. */
  private readonly comparingControls: Controller[] = [];

  constructor(
    initial: Settings,
    private readonly onChange: (patch: Partial<Settings>) => void,
    actions: PanelActions = {},
    container?: HTMLElement,
  ) {
    this.values = { ...initial };
    this.latest = initial;
    this.gui = new GUI({ title: 'Geometry-based shading', container, width: 300 });
    // a landmark of its own: lil-gui places itself in <body>, outside <main>
    this.gui.domElement.setAttribute('role', 'complementary');
    this.gui.domElement.setAttribute('aria-label', 'controls');
    const folders = this.folders;
    for (const key of SETTING_KEYS) {
      const spec = SETTINGS_SCHEMA[key];
      let folder = folders.get(spec.folder);
      if (!folder) {
        folder = spec.folder === 'Model' ? this.gui : this.gui.addFolder(spec.folder);
        if (spec.folder !== 'Model' && spec.folder !== 'Enhancement') folder.close();
        folders.set(spec.folder, folder);
      }
      const controller = this.addController(folder, key);
      controller.name(spec.label);
      controller.domElement.title = SETTINGS_HELP[key];
      controller.onChange((value: unknown) => this.onChange(this.patchFor(key, value)));
      this.controllers.set(key, controller);
    }
    if (actions.frame) {
      const frame = { 'frame (F)': actions.frame };
      this.gui.add(frame, 'frame (F)').domElement.title =
        'Views the model from a 3/4 angle: front right, from above, at a distance that fits it.';
    }
    const compare = folders.get('Compare');
    if (compare) {
      const editSide = compare
        .add(this.editing, 'side', ['right', 'left'])
        .name('edit side')
        .onChange(() => {
          this.update(this.latest);
          actions.editSide?.(this.editing.side);
        });
      editSide.domElement.title =
        'Which side of the comparison the Enhancement, Blinn-Phong, Toon and Gooch controls edit. The left side keeps its own values; the model, camera and light are shared.';
      const reset = { 'left = right': () => this.onChange({ left: {} }) };
      const resetControl = compare.add(reset, 'left = right');
      resetControl.domElement.title = "Drops the left side's own parameters: it follows the right side again (its mode stays).";
      this.comparingControls.push(editSide, resetControl);
    }
    const presets = this.gui.addFolder('Presets');
    const presetActions = {
      default: () => this.onChange(PRESETS.default),
      seed: () => this.onChange(PRESETS.seed),
      compareMethods: () => this.onChange(PRESETS['compare-methods']),
    };
    presets.add(presetActions, 'default').name('default look').domElement.title =
      'The project defaults: sigma 2, separate lambdas, G in every style.';
    presets.add(presetActions, 'seed').name('seed-compatible').domElement.title =
      "The student's choices: one lambda (1.1) for both uses, G in Blinn-Phong only, his curvature, weights and colours.";
    presets.add(presetActions, 'compareMethods').name('compare methods').domElement.title =
      "The paper's enhanced Blinn-Phong (right) beside radiance scaling (Vergne 2010, left) on the bunny, side by side.";
    if (actions.copyLink) {
      const share = { 'copy link': actions.copyLink };
      this.gui.add(share, 'copy link').domElement.title =
        'Copies a link to exactly this view: model, mode, every parameter, camera and light.';
    }
    if (actions.toggleEquations) {
      const equations = { 'equations (E)': actions.toggleEquations };
      this.gui.add(equations, 'equations (E)').domElement.title =
        "Shows or hides the current mode's equations (sharpening n', curvature mapping P, reflectance scale G, the style's shading formula) with the live parameter values, of the side being edited.";
    }
    this.addExportFolder(actions);
    this.showWhatApplies();
  }

  /** Export scale is a choice of the moment, not a setting: it is not in the URL. */
  private addExportFolder({ savePng, saveFigure, saveMethodsFigure }: PanelActions): void {
    if (!savePng || !saveFigure) return;
    const folder = this.gui.addFolder('Export');
    folder.close();
    const values = { scale: 2 as ExportScale };
    const scales = Object.fromEntries(EXPORT_SCALES.map((s) => [`${s}x`, s]));
    folder.add(values, 'scale', scales).domElement.title =
      'Pixels per pixel of the canvas: 2x and 4x render the same view at a higher resolution.';
    const button = (label: string, help: string, action: (scale: ExportScale) => Promise<void>) => {
      const run = {
        [label]: () => {
          controller.disable();
          void action(values.scale).finally(() => controller.enable());
        },
      };
      const controller = folder.add(run, label);
      controller.domElement.title = help;
    };
    button(
      'save PNG',
      'Saves what the canvas shows as a PNG; its metadata and file name hold the state (the link and every setting).',
      savePng,
    );
    button(
      'save figure',
      'Saves one PNG with Blinn-Phong, toon and Gooch (rows), plain and enhanced (columns), labelled, with the parameters as a caption.',
      saveFigure,
    );
    if (saveMethodsFigure)
      button(
        'save methods figure',
        'Saves one PNG with plain and enhanced Blinn-Phong, radiance scaling, the screen-space cavity and exaggerated shading (columns) on the bunny, bumpy and the wave (rows), or on the loaded file alone.',
        saveMethodsFigure,
      );
  }

  /**
   * A file is shown (its name) or a built-in model again (null): the model control then
   * names the file first, so it never claims a built-in model that is not on screen.
   */
  showLoadedModel(name: string | null): void {
    this.loadedModelName = name;
    const builtin = SETTINGS_SCHEMA.model.kind === 'enum' ? SETTINGS_SCHEMA.model.options : [];
    const options: Record<string, string> = name === null ? {} : { [`${name} (file)`]: LOADED_FILE };
    for (const id of builtin) options[id] = id;
    this.controllers.get('model')?.options(options);
    this.update(this.latest);
  }

  /** A lesson step's controls: marked, their folders opened (an empty list clears the marks). */
  highlight(keys: readonly string[]): void {
    for (const [key, controller] of this.controllers) {
      const marked = keys.includes(key);
      controller.domElement.classList.toggle('lesson-highlight', marked);
      if (marked) controller.parent.open();
    }
  }

  /** Shows settings changed elsewhere (URL, API, keys, orbit). */
  update(settings: Settings): void {
    this.latest = settings;
    const left = this.editing.side === 'left' && settings.compare !== 'off';
    Object.assign(this.values, settings);
    if (left) {
      const leftSettings = sideSettings(settings, 'left');
      for (const key of SIDE_PARAMETER_KEYS) (this.values as unknown as Record<string, unknown>)[key] = leftSettings[key];
    }
    if (this.loadedModelName !== null) (this.values as unknown as Record<string, unknown>).model = LOADED_FILE;
    for (const name of SIDE_FOLDERS) this.folders.get(name)?.title(left ? `${name} — left side` : name);
    for (const controller of this.controllers.values()) controller.updateDisplay();
    this.showWhatApplies();
  }

  /**
   * Only the controls that act on the current model, mode and estimator are shown (a
   * parameter overridden by another is disabled); a folder with none left is hidden.
   */
  private showWhatApplies(): void {
    const settings = this.latest;
    const context = { editedSide: this.editing.side, loadedFile: this.loadedModelName !== null };
    for (const [key, controller] of this.controllers) {
      const state = applicability(key, settings, context);
      controller.show(state !== 'hidden');
      controller.enable(state === 'shown');
    }
    for (const controller of this.comparingControls) controller.show(settings.compare !== 'off');
    for (const folder of this.folders.values()) {
      if (folder !== this.gui) folder.show(folder.controllers.some((controller) => !isHidden(controller)));
    }
  }

  /** A change of one control: to the left side's own values while that side is edited. */
  private patchFor(key: ParameterKey, value: unknown): Partial<Settings> {
    if (this.editing.side === 'left' && this.latest.compare !== 'off' && SIDE_KEYS.has(key)) {
      return { left: { ...this.latest.left, [key]: value } };
    }
    return { [key]: value } as Partial<Settings>;
  }

  private addController(folder: GUI, key: ParameterKey): Controller {
    const spec = SETTINGS_SCHEMA[key];
    switch (spec.kind) {
      case 'number':
        // A slider over many decades is useless; such ranges get a plain field (still clamped).
        return spec.min > 0 && spec.max / spec.min > 1e4
          ? folder.add(this.values, key)
          : folder.add(this.values, key, spec.min, spec.max, spec.step);
      case 'enum': {
        const labels =
          key === 'mode'
            ? Object.fromEntries(MODES.map((m) => [`${m.key}  ${m.label}`, m.id]))
            : key === 'upAxis'
              ? Object.fromEntries(
                  spec.options.map((axis) => [axis.startsWith('-') ? `−${axis.slice(1).toUpperCase()}` : `+${axis.toUpperCase()}`, axis]),
                )
              : spec.options;
        return folder.add(this.values, key, labels);
      }
      case 'boolean':
        return folder.add(this.values, key);
      case 'color':
        return folder.addColor(this.values, key);
      case 'text':
        return folder.add(this.values, key, { '(none)': '', ...Object.fromEntries(spec.options.map((id) => [id, id])) });
    }
  }
}
