/**
 * Every parameter's panel declaration (parameterPanel.ts), gathered from the shared folders
 * (parameters/*Panel.ts) and the style folders' texts (src/modes/texts.ts): the panel's tooltips
 * and applicability, and the docs tables' texts. Beside SETTINGS_SCHEMA, not in it, so that
 * the viewer's first download, which reads only the ranges, does not carry the texts (issue 14).
 */
import { SETTING_KEYS, type ParameterKey } from './Settings.ts';
import type { AllPanelDeclarations, PanelFacts } from './parameterPanel.ts';
import { MODEL_PANEL } from './parameters/modelPanel.ts';
import { COMPARE_PANEL } from './parameters/comparePanel.ts';
import { ENHANCEMENT_PANEL } from './parameters/enhancementPanel.ts';
import { LIGHT_AND_VIEW_PANEL } from './parameters/lightAndViewPanel.ts';
import { LESSON_PANEL } from './parameters/lessonPanel.ts';
import { STYLE_TEXTS } from '../modes/texts.ts';

const gathered: Record<string, PanelFacts> = Object.assign(
  {},
  MODEL_PANEL,
  COMPARE_PANEL,
  ENHANCEMENT_PANEL,
  ...STYLE_TEXTS.map((texts) => texts.parameters),
  LIGHT_AND_VIEW_PANEL,
  LESSON_PANEL,
);
// a style folder with parameters but no line in src/modes/panels.ts
const missing = SETTING_KEYS.filter((key) => !Object.hasOwn(gathered, key));
if (missing.length > 0) throw new Error(`no panel declaration (tooltip) for ${missing.join(', ')}: see src/modes/texts.ts`);

export const PARAMETER_PANEL = gathered as AllPanelDeclarations;

export const SETTINGS_HELP: { readonly [K in ParameterKey]: string } = Object.fromEntries(
  SETTING_KEYS.map((key) => [key, PARAMETER_PANEL[key].help]),
) as Record<ParameterKey, string>;
