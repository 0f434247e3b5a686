/**
 * Which settings the panel shows: every key of the schema is classified for every mode, and
 * the rules are checked against what the shaders read (src/render/shaderVariant.ts).
 */
import { test, expect } from '@playwright/test';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { applyPatch, validatePatch } from '../../src/settings/validateSettings.ts';
import { settingsFromQuery } from '../../src/settings/urlState.ts';
import { applicability } from '../../src/settings/applicability.ts';
import { SETTING_KEYS, type Settings } from '../../src/settings/Settings.ts';
import { MODE_IDS } from '../../src/settings/modes.ts';
import { shaderVariant } from '../../src/render/shaderVariant.ts';

const right = { editedSide: 'right', loadedFile: false } as const;
const at = (patch: Partial<Settings>) => applyPatch({ ...DEFAULT_SETTINGS }, patch);
const shownKeys = (settings: Settings, context = right) => SETTING_KEYS.filter((key) => applicability(key, settings, context) !== 'hidden');

test('tessellation only for a generated shape, not for bumpy, the bunny or a loaded file', () => {
  expect(applicability('tessellation', at({ model: 'torus' }), right)).toBe('shown');
  expect(applicability('tessellation', at({ model: 'bunny' }), right)).toBe('hidden');
  expect(applicability('tessellation', at({ model: 'bumpy' }), right)).toBe('hidden');
  expect(applicability('tessellation', at({ model: 'torus' }), { ...right, loadedFile: true })).toBe('hidden');
});

test('the crease angle only while hard edges are kept (auto or on)', () => {
  expect(applicability('creaseAngle', at({ creases: 'off' }), right)).toBe('hidden');
  expect(applicability('creaseAngle', at({ creases: 'auto' }), right)).toBe('shown');
  expect(applicability('creaseAngle', at({ creases: 'on' }), right)).toBe('shown');
});

test('hessian foreshortening only with the hessian estimator, where curvature is used', () => {
  expect(applicability('hessianForeshortening', at({ curvatureMethod: 'hessian' }), right)).toBe('shown');
  for (const method of ['shape-operator', 'vertex', 'seed'] as const) {
    expect(applicability('hessianForeshortening', at({ curvatureMethod: method }), right), method).toBe('hidden');
  }
  // plain Blinn-Phong computes no curvature at all
  expect(applicability('hessianForeshortening', at({ mode: 'blinn-phong', curvatureMethod: 'hessian' }), right)).toBe('hidden');
  expect(applicability('curvatureMethod', at({ mode: 'blinn-phong' }), right)).toBe('hidden');
});

test('for every mode, the enhancement controls shown are exactly what its shader reads', () => {
  for (const mode of MODE_IDS) {
    for (const reflectanceScaling of ['all-styles', 'blinn-phong-only'] as const) {
      const settings = at({ mode, reflectanceScaling, curvatureMethod: 'hessian' });
      const variant = shaderVariant(settings);
      const defines = Object.keys(variant.defines);
      const shown = (key: (typeof SETTING_KEYS)[number]) => applicability(key, settings, right) !== 'hidden';
      const label = `${mode}, ${reflectanceScaling}`;
      expect(shown('sigma'), label).toBe(variant.needsSmoothedNormal);
      expect(shown('lambdaSharp'), label).toBe(variant.needsSmoothedNormal);
      expect(shown('curvatureMethod'), label).toBe(defines.includes('USE_CURVATURE'));
      // the peer methods' pre-pass has its f fixed (NORMAL_BUFFER_*); only the hessian's reads the setting
      const prePass = variant.depthGradientPass ? Object.keys(variant.depthGradientPass.defines) : [];
      expect(shown('hessianForeshortening'), label).toBe(prePass.length > 0 && !prePass.some((name) => name.startsWith('NORMAL_BUFFER_')));
      expect(shown('radianceEnhancement'), label).toBe(defines.includes('STYLE_RADIANCE_SCALING'));
      expect(shown('radianceInvert'), label).toBe(defines.includes('STYLE_RADIANCE_SCALING'));
      expect(shown('cavityRidge'), label).toBe(defines.includes('STYLE_SCREEN_SPACE_CAVITY'));
      expect(shown('cavityValley'), label).toBe(defines.includes('STYLE_SCREEN_SPACE_CAVITY'));
      for (const key of ['exaggeratedScales', 'exaggeratedSigma0', 'exaggeratedContribution', 'exaggeration'] as const)
        expect(shown(key), label).toBe(defines.includes('STYLE_EXAGGERATED_SHADING'));
      expect(shown('alpha'), label).toBe(defines.includes('USE_REFLECTANCE_SCALING'));
      expect(shown('lambdaCurv'), label).toBe(defines.includes('USE_REFLECTANCE_SCALING'));
      expect(shown('curvatureRange'), label).toBe(defines.includes('STYLE_CURVATURE_VIEW'));
      expect(shown('toonQ'), label).toBe(defines.includes('STYLE_TOON'));
      expect(shown('goochA'), label).toBe(defines.includes('STYLE_GOOCH'));
      expect(shown('ka'), label).toBe(
        ['STYLE_BLINN_PHONG', 'STYLE_LAMBERT', 'STYLE_RADIANCE_SCALING', 'STYLE_SCREEN_SPACE_CAVITY'].some((name) =>
          defines.includes(name),
        ),
      );
      // the views, the mask and the MatCap (fixed to the view) read no light
      expect(shown('lightAzimuth'), label).toBe(
        !['STYLE_NORMAL_VIEW', 'STYLE_CURVATURE_VIEW', 'STYLE_MASK_VIEW', 'STYLE_MATCAP'].some((name) => defines.includes(name)),
      );
      expect(shown('matcapRim'), label).toBe(defines.includes('STYLE_MATCAP'));
    }
  }
});

test('a linked lambda disables lambda curvature; the view, model and background always show', () => {
  expect(applicability('lambdaCurv', at({ linkLambdas: true }), right)).toBe('disabled');
  expect(applicability('lambdaCurv', at({ linkLambdas: false }), right)).toBe('shown');
  for (const mode of MODE_IDS) {
    const shown = shownKeys(at({ mode }));
    for (const key of [
      'mode',
      'model',
      'modelScale',
      'upAxis',
      'compare',
      'cameraAzimuth',
      'cameraElevation',
      'cameraDistance',
      'background',
    ] as const) {
      expect(shown, `${mode}: ${key}`).toContain(key);
    }
  }
});

test('comparing: the edited side decides the shading parameters; the light shows if either side shades', () => {
  const settings = at({ compare: 'split', mode: 'enhanced-toon', compareLeftMode: 'normal' });
  expect(applicability('toonQ', settings, right)).toBe('shown');
  expect(applicability('toonQ', settings, { ...right, editedSide: 'left' })).toBe('hidden');
  expect(applicability('lightAzimuth', settings, { ...right, editedSide: 'left' })).toBe('shown');
  expect(applicability('splitPosition', settings, right)).toBe('shown');
  expect(applicability('differenceGain', settings, right)).toBe('hidden');
  expect(applicability('compareLeftMode', at({ compare: 'off' }), right)).toBe('hidden');
});

test('the URL and the API still accept every key, whatever applies', () => {
  const warnings: string[] = [];
  const settings = settingsFromQuery(
    '?mode=normal&model=bunny&tessellation=5000&toonQ=7&hessianForeshortening=0.4&goochA=0.3',
    { ...DEFAULT_SETTINGS },
    (w) => warnings.push(w),
  );
  expect(warnings).toEqual([]);
  expect(settings).toMatchObject({ tessellation: 5000, toonQ: 7, hessianForeshortening: 0.4, goochA: 0.3 });
  expect(shownKeys(settings)).not.toContain('toonQ');
  expect(validatePatch({ curvatureRange: 50, splitPosition: 0.3 }, (w) => warnings.push(w))).toEqual({
    curvatureRange: 50,
    splitPosition: 0.3,
  });
  expect(warnings).toEqual([]);
});

test('P is built without pow where alpha is 2 or 1, and only where reflectance scaling is drawn', () => {
  const defines = (patch: Partial<Settings>) =>
    Object.keys(shaderVariant(at(patch)).defines).filter((name) => name.startsWith('CURVATURE_MAPPING_'));
  expect(defines({ mode: 'enhanced-blinn-phong', alpha: 2 })).toEqual(['CURVATURE_MAPPING_SQUARE']);
  expect(defines({ mode: 'enhanced-blinn-phong', alpha: 1 })).toEqual(['CURVATURE_MAPPING_LINEAR']);
  expect(defines({ mode: 'enhanced-blinn-phong', alpha: 1.5 })).toEqual([]);
  expect(defines({ mode: 'blinn-phong', alpha: 2 })).toEqual([]);
  expect(defines({ mode: 'enhanced-curvature', alpha: 2 })).toEqual([]);
});
