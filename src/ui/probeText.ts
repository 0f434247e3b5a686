/**
 * The pixel probe's readout as lines of text: what each quantity is, in the method's
 * terms, with the value at the probed pixel. Pure, so that it is tested in Node.
 */
import type { ProbeReading } from '../app/probeReading.ts';
import type { Settings } from '../settings/Settings.ts';
import { isPeerMethod, modeInfo, scalesReflectance, styleOf } from '../settings/modes.ts';
import { sideSettings } from '../settings/compareSides.ts';
import { STYLE_TEXTS } from '../modes/texts.ts';
import type { StyleProbe } from '../modes/styleTexts.ts';
import { smoothingOf } from '../settings/smoothing.ts';

export interface ProbeLine {
  label: string;
  value: string;
}

// what each style's folder says of it (src/modes/<style>/texts.ts)
const PROBES = new Map<string, StyleProbe>(STYLE_TEXTS.map((texts) => [texts.style, texts.probe ?? {}]));

/** `settings` are the app's; a reading from the left side is labelled with that side's own values. */
export function probeLines(reading: ProbeReading, appSettings: Settings): ProbeLine[] {
  const settings = reading.side ? sideSettings(appSettings, reading.side) : appSettings;
  const info = modeInfo(reading.mode);
  const style = styleOf(reading.mode);
  const probe = PROBES.get(info.style)!;
  const side = reading.side ? ` (${reading.side} side)` : '';
  if (!reading.covered) return [{ label: info.label + side, value: 'background: no surface here' }];
  const delta = probe.delta ?? 'ρ_d = n·l';
  const lambdaCurv = settings.linkLambdas ? settings.lambdaSharp : settings.lambdaCurv;
  const gUsed = scalesReflectance(reading.mode, settings.reflectanceScaling);
  const hessian = settings.curvatureMethod === 'hessian';
  const lines: ProbeLine[] = [
    { label: 'mode', value: info.label + side },
    { label: 'n (view space)', value: vector(reading.normal) },
    {
      // with a detail floor the buffer holds n − (n_σ0 − n_s), so that n − it is the band
      label:
        smoothingOf(settings).detailSigma > 0
          ? `n − (n_σ0 − n_s) (σ = ${number(settings.sigma)} %, σ0 = ${number(smoothingOf(settings).detailSigma)} %)`
          : `n_s (σ = ${number(settings.sigma)} % of radius)`,
      value: vector(reading.smoothedNormal),
    },
    { label: `n′ = normalize(n + ${number(settings.lambdaSharp)} (n − n_s))`, value: vector(reading.sharpenedNormal) },
    // pass 1 of the hessian method holds n' only, so its k(n) would repeat k(n')
    {
      label: 'k(n), mean curvature × radius',
      value: hessian ? 'n/a: the hessian method’s pass 1 holds n′ only' : number(reading.curvatureOfNormal),
    },
    { label: 'k(n′)', value: number(reading.curvatureOfSharpened) },
    { label: `δ(n): ${delta}`, value: number(reading.deltaOfNormal) },
    { label: 'δ(n′)', value: number(reading.deltaOfSharpened) },
    { label: `P = (${number(lambdaCurv)} |k(n′)|)^${number(settings.alpha)}`, value: number(reading.curvatureMapping) },
    { label: 'G(δ(n′), P)', value: number(reading.reflectanceScale) },
  ];
  if (probe.peer)
    lines.push(
      { label: probe.peer.curvature, value: number(reading.peerCurvature) },
      { label: probe.peer.factor, value: number(reading.peerFactor) },
    );
  // k where the style shows it (the curvature view), G where the light shades it and the scope lets G act
  const k = style.showsCurvature === true;
  lines.push({
    label: 'this mode uses',
    value:
      probe.uses ??
      (isPeerMethod(reading.mode)
        ? "n and its own screen-space c; n_s, n', k, P and G above are the paper's at this pixel, for comparison"
        : info.enhanced
          ? `n′${k ? ', k(n′)' : ''}${gUsed ? ' and G' : style.lit ? ', not G (G applies to Blinn-Phong only)' : ''}`
          : `n${k ? ' and k(n)' : ' and δ(n)'}; the enhanced values show its enhanced form`),
  });
  return lines;
}

function number(value: number): string {
  if (!Number.isFinite(value)) return String(value);
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  return magnitude >= 1e4 || magnitude < 1e-3 ? value.toExponential(2) : Number(value.toPrecision(4)).toString();
}

function vector(v: readonly number[]): string {
  return `(${v.map((c) => c.toFixed(3)).join(', ')})`;
}
