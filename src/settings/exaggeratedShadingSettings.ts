/**
 * The parameters of exaggerated shading (Rusinkiewicz, Burns & DeCarlo 2006), in their own
 * file so that Settings.ts stays short; SETTINGS_SCHEMA spreads them in (their meanings are
 * in settingsHelp.ts).
 */
import { MAX_EXAGGERATED_SCALES } from './modes.ts';
import { num } from './parameterSpec.ts';

export interface ExaggeratedShadingSettings {
  exaggeratedScales: number;
  exaggeratedSigma0: number;
  exaggeratedContribution: number;
  exaggeration: number;
}

export const EXAGGERATED_SHADING_SCHEMA = {
  exaggeratedScales: num('Peer methods', 'exaggerated scales', 1, MAX_EXAGGERATED_SCALES, 1),
  exaggeratedSigma0: num('Peer methods', 'exaggerated sigma_0 (% radius)', 0, 4, 0.05),
  exaggeratedContribution: num('Peer methods', 'exaggerated contribution b', -2, 1, 0.1),
  exaggeration: num('Peer methods', 'exaggeration a', 0, 1000, 0.5),
} as const;

/** The paper is silent on defaults; these are ours (docs/methods-compared.md says why). */
export const EXAGGERATED_SHADING_DEFAULTS: ExaggeratedShadingSettings = {
  // sigma 0.7 ... 22 % of the model radius (0.5 ... 16 mean edge lengths of bumpy, the old default):
  // the finest relief of the scans stays
  exaggeratedScales: 6,
  exaggeratedSigma0: 0.7,
  exaggeratedContribution: 0,
  exaggeration: 8,
};
