/**
 * The pixel probe's readout as lines of text: what each quantity is, in the method's
 * terms, with the value at the probed pixel. Pure, so that it is tested in Node.
 */
import type { ProbeReading } from '../app/probeReading.ts';
import type { Settings } from '../settings/Settings.ts';
import { isPeerMethod, modeInfo, scalesReflectance } from '../settings/modes.ts';
import { sideSettings } from '../settings/compareSides.ts';

export interface ProbeLine {
  label: string;
  value: string;
}

// what delta is in a style, where it is not rho_d = n.l
const DELTA_NAMES: Readonly<Record<string, string>> = {
  toon: 'δ_d, quantised',
  gooch: 't = (1 + n·l)/2',
};

/** `settings` are the app's; a reading from the left side is labelled with that side's own values. */
export function probeLines(reading: ProbeReading, appSettings: Settings): ProbeLine[] {
  const settings = reading.side ? sideSettings(appSettings, reading.side) : appSettings;
  const info = modeInfo(reading.mode);
  const side = reading.side ? ` (${reading.side} side)` : '';
  if (!reading.covered) return [{ label: info.label + side, value: 'background: no surface here' }];
  const delta = DELTA_NAMES[info.style] ?? 'ρ_d = n·l';
  const lambdaCurv = settings.linkLambdas ? settings.lambdaSharp : settings.lambdaCurv;
  const gUsed = scalesReflectance(reading.mode, settings.reflectanceScaling);
  const hessian = settings.curvatureMethod === 'hessian';
  const lines: ProbeLine[] = [
    { label: 'mode', value: info.label + side },
    { label: 'n (view space)', value: vector(reading.normal) },
    {
      // with a detail floor the buffer holds n − (n_σ0 − n_s), so that n − it is the band
      label:
        settings.detailSigma > 0
          ? `n − (n_σ0 − n_s) (σ = ${number(settings.sigma)} %, σ0 = ${number(settings.detailSigma)} %)`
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
  if (info.style === 'radiance-scaling') {
    lines.push(
      { label: 'c, radiance-scaling curvature', value: number(reading.peerCurvature) },
      { label: 'σ(ρ_d, c), its scaling of ρ_d', value: number(reading.peerFactor) },
    );
  } else if (info.style === 'screen-space-cavity') {
    lines.push(
      { label: 'c, cavity curvature', value: number(reading.peerCurvature) },
      { label: 'c + 1, its factor on the colour', value: number(reading.peerFactor) },
    );
  } else if (info.style === 'exaggerated-shading') {
    lines.push(
      { label: 'c = 0.5 + 0.5 Σ k_i clamp(a n_i·l_i), the shade', value: number(reading.peerCurvature) },
      { label: 'n_0·l_0, the finest scale against its light ⟂ n_1', value: number(reading.peerFactor) },
    );
  }
  lines.push({
    label: 'this mode uses',
    value: isPeerMethod(reading.mode)
      ? info.style === 'exaggerated-shading'
        ? "its own normals n_i at several scales and c; n_s, n', k, P and G above are the paper's at this pixel, for comparison"
        : "n and its own screen-space c; n_s, n', k, P and G above are the paper's at this pixel, for comparison"
      : info.enhanced
        ? `n′${info.style === 'curvature-view' ? ', k(n′)' : ''}${gUsed ? ' and G' : info.style === 'normal-view' || info.style === 'curvature-view' ? '' : ', not G (G applies to Blinn-Phong only)'}`
        : `n${info.style === 'curvature-view' ? ' and k(n)' : ' and δ(n)'}; the enhanced values show its enhanced form`,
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
