/**
 * The equations panel's text: for every mode the formula of the method, with the live
 * parameter values in it, and for a comparison the values of the side that is edited.
 */
import { test, expect } from '@playwright/test';
import { equationsFor, formatValue, lineText } from '../../src/ui/equationText.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { MODES, type ModeId } from '../../src/settings/modes.ts';
import type { Settings } from '../../src/settings/Settings.ts';

const text = (settings: Settings, side: 'left' | 'right' = 'right') => {
  const equations = equationsFor(settings, side);
  return { title: equations.title, body: equations.lines.map(lineText).join('\n'), notes: equations.notes.join('\n') };
};
const withMode = (mode: ModeId, patch: Partial<Settings> = {}): Settings => ({ ...DEFAULT_SETTINGS, mode, ...patch });

test('every mode: its own formula; the enhanced ones add the sharpening with lambda and sigma', () => {
  const expected: Record<ModeId, RegExp> = {
    lambert: /I = 0\.\d\d·L_a \+ 0\.\d\d·ρ_d·L_d/,
    'blinn-phong': /I = .*ρ_s·L_s/,
    'enhanced-blinn-phong': /I = .*G\(ρ_d,P\)·L_d/,
    toon: /δ_d = ⌊0\.5 \+ \d+·ρ_d\^/,
    'enhanced-toon': /G\(δ_d,P\)/,
    gooch: /k_cool = k_blue \+ 0\.\d\d·k_d/,
    'enhanced-gooch': /I = mix\(k_cool, k_warm, G\(t,P\)\)/,
    normal: /RGB = 0\.5·n \+ 0\.5/,
    'enhanced-normal': /RGB = 0\.5·n' \+ 0\.5/,
    curvature: /colour = diverging\(k \//,
    'enhanced-curvature': /colour = diverging\(k \//,
    mask: /RGB = 0\.5 \+ 0\.5·clamp\(4\(n − n_s\), −1, 1\)/,
    'radiance-scaling': /I = 0\.\d\d·L_a \+ 0\.\d\d·ρ_d·σ\(ρ_d,c\)·L_d/,
    'screen-space-cavity': /I = \(.*ρ_s·L_s\)·\(c \+ 1\)/,
    'exaggerated-shading': /c = 0\.5 \+ 0\.5·Σ_ik_i·clamp\(8\.0·n_i·l_i, −1, 1\)/,
    matcap: /I = mix\(rim, centre, t\) \+ 0\.30·max\(n·h, 0\)\^40/,
  };
  const titles = new Set<string>();
  const problems: string[] = [];
  for (const mode of MODES) {
    const { title, body } = text(withMode(mode.id, { lambdaSharp: 2.35, sigma: 3.15 }));
    titles.add(title);
    if (!expected[mode.id].test(body)) problems.push(`${mode.id}: no ${expected[mode.id]} in\n${body}`);
    const sharpening = body.includes("n' = normalize(n + 2.35 (n − n_s))") && body.includes('σ = 3.15 % of the model radius');
    if (sharpening !== mode.enhanced) problems.push(`${mode.id}: sharpening shown ${sharpening}, enhanced ${mode.enhanced}`);
  }
  expect(problems).toEqual([]);
  expect(titles.size).toBe(MODES.length);
});

test('live values: the curvature mapping P and the shading weights carry the current numbers', () => {
  const settings = withMode('enhanced-blinn-phong', {
    lambdaCurv: 0.125,
    alpha: 1.7,
    ka: 0.15,
    kd: 0.55,
    ks: 0.42,
    shininess: 64,
    linkLambdas: false,
  });
  const { body } = text(settings);
  expect(body).toContain('P = (0.125·|k|)^1.70');
  expect(body).toContain('G(δ,P) = δ / (δ + (1 − δ)·e^P)');
  expect(body).toContain('I = 0.15·G(1,P)·L_a + 0.55·G(ρ_d,P)·L_d + 0.42·G(ρ_s,P)·L_s');
  expect(body).toContain("(n'·h)^64");
  // one lambda for both: P uses lambda sharpen, and the panel says so
  const linked = text({ ...settings, linkLambdas: true, lambdaSharp: 1.1, lambdaCurv: 1.1 });
  expect(linked.body).toContain('P = (1.10·|k|)^1.70');
  expect(linked.notes).toContain('one lambda for both');
  // a negative lambda smooths: the sign is in the formula, not "+ -0.5"
  expect(text({ ...settings, lambdaSharp: -0.5 }).body).toContain("n' = normalize(n − 0.50 (n − n_s))");
});

test('G only where the scope says: enhanced toon under "blinn-phong-only" has no G and a note why', () => {
  const scoped = text(withMode('enhanced-toon', { reflectanceScaling: 'blinn-phong-only' }));
  expect(scoped.body).not.toContain('G(');
  expect(scoped.notes).toContain('G is not applied');
  expect(text(withMode('enhanced-toon', { reflectanceScaling: 'all-styles' })).body).toContain('G(δ_d,P)');
});

test('comparison: the title names the side, and the left side shows its own mode and values', () => {
  const settings = withMode('enhanced-gooch', {
    compare: 'split',
    compareLeftMode: 'enhanced-toon',
    lambdaSharp: 2,
    left: { lambdaSharp: 0.75, toonQ: 5 },
  });
  const right = text(settings, 'right');
  const left = text(settings, 'left');
  expect(right.title).toBe('Enhanced Gooch (Eq. 14) — right side');
  expect(right.body).toContain('normalize(n + 2.00 (n − n_s))');
  expect(left.title).toBe('Enhanced toon (Eq. 13) — left side');
  expect(left.body).toContain('normalize(n + 0.75 (n − n_s))');
  expect(left.body).toContain('⌊0.5 + 5·ρ_d^');
  // without a comparison there is one side only, whatever the panel edits
  expect(text({ ...settings, compare: 'off' }, 'left').title).toBe('Enhanced Gooch (Eq. 14)');
  // the difference view adds its own formula with the gain
  expect(text({ ...settings, compare: 'difference', differenceGain: 8 }).body).toContain('diverging(8·(Y_right − Y_left))');
});

test("numbers keep the slider step's decimals, more only when the value has them", () => {
  expect(formatValue('lambdaSharp', 2)).toBe('2.00');
  expect(formatValue('lambdaCurv', 0.08)).toBe('0.080');
  expect(formatValue('lambdaCurv', 0.0825)).toBe('0.0825');
  expect(formatValue('toonQ', 4)).toBe('4');
  expect(formatValue('lambdaSharp', -0.25)).toBe('−0.25');
});
