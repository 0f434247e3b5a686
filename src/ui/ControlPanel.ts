/**
 * The lil-gui panel, generated from SETTINGS_SCHEMA: one controller per setting, with
 * the schema's help text as its tooltip. It edits a copy and sends each change to the app.
 */
import GUI, { type Controller } from 'lil-gui';
import { SETTINGS_SCHEMA, SETTING_KEYS, type Settings } from '../settings/Settings.ts';
import { MODES } from '../settings/modes.ts';
import { PRESETS } from '../settings/presets.ts';

export class ControlPanel {
  readonly gui: GUI;
  private readonly values: Settings;
  private readonly controllers = new Map<keyof Settings, Controller>();

  constructor(
    initial: Settings,
    private readonly onChange: (patch: Partial<Settings>) => void,
    actions: { copyLink?: () => void; toggleEquations?: () => void } = {},
    container?: HTMLElement,
  ) {
    this.values = { ...initial };
    this.gui = new GUI({ title: 'Geometry-based shading', container, width: 300 });
    const folders = new Map<string, GUI>();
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
      controller.domElement.title = spec.help;
      controller.onChange((value: unknown) => this.onChange({ [key]: value } as Partial<Settings>));
      this.controllers.set(key, controller);
    }
    const presets = this.gui.addFolder('Presets');
    const presetActions = {
      default: () => this.onChange(PRESETS.default),
      seed: () => this.onChange(PRESETS.seed),
    };
    presets.add(presetActions, 'default').name('default look').domElement.title = 'The project defaults: sigma 2, separate lambdas, G in every style.';
    presets.add(presetActions, 'seed').name('seed-compatible').domElement.title = 'The student\'s choices: one lambda (1.1) for both uses, G in Blinn-Phong only, his curvature, weights and colours.';
    if (actions.copyLink) {
      const share = { 'copy link': actions.copyLink };
      this.gui.add(share, 'copy link').domElement.title = 'Copies a link to exactly this view: model, mode, every parameter, camera and light.';
    }
    if (actions.toggleEquations) {
      const equations = { 'equations (E)': actions.toggleEquations };
      this.gui.add(equations, 'equations (E)').domElement.title = 'Shows or hides the formula of the current mode with the live values.';
    }
  }

  /** Shows settings changed elsewhere (URL, API, keys, orbit). */
  update(settings: Settings): void {
    Object.assign(this.values, settings);
    for (const controller of this.controllers.values()) controller.updateDisplay();
  }

  private addController(folder: GUI, key: keyof Settings): Controller {
    const spec = SETTINGS_SCHEMA[key];
    switch (spec.kind) {
      case 'number':
        // A slider over many decades is useless; such ranges get a plain field (still clamped).
        return spec.min > 0 && spec.max / spec.min > 1e4 ? folder.add(this.values, key) : folder.add(this.values, key, spec.min, spec.max, spec.step);
      case 'enum': {
        const labels = key === 'mode' ? Object.fromEntries(MODES.map((m) => [`${m.key}  ${m.label}`, m.id])) : spec.options;
        return folder.add(this.values, key, labels);
      }
      case 'boolean':
        return folder.add(this.values, key);
      case 'color':
        return folder.addColor(this.values, key);
    }
  }
}
