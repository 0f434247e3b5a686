/**
 * report.html: runs the curvature sweep, then the picture-quality sweep, in this browser
 * and shows the report. Also the entry point of `npm run report` (scripts/report.mjs opens
 * it with ?autorun=<sweep>). The shared scans are fetched from shared-models/<file>
 * (the script serves its models folder there; ?modelsDir= only names it in messages).
 * ?pictureOnly=1 leaves the analytic surfaces out of the curvature sweep (its invariance
 * runs and targets still run), for quicker picture-quality runs. ?scaleOnly=1 runs only
 * the scale section (issue 24).
 */
import { ShadingApp } from '../app/ShadingApp.ts';
import { DEFAULT_SETTINGS } from '../settings/presets.ts';
import { checkWebGL2 } from '../app/checkWebGL2.ts';
import { runSweep, SWEEP_VIEW, SWEEPS, type SweepConfig, type SweepResult } from './sweep.ts';
import { figureRows, lessonFigureSvg } from './lessonFigure.ts';
import { reportCsv, reportHtml, reportMarkdownSummary } from './reportDocument.ts';
import { PICTURE_QUALITY_SWEEPS, runPictureQuality, type PictureQualityHost } from './pictureQualitySweep.ts';
import { pictureQualityCsv, pictureQualityMarkdown } from './pictureQualityDocument.ts';
import { parseObj } from '../loaders/parseObj.ts';
import { measureNoise, measureStrength, noisySurface, runScale, SCALE_SWEEPS, type MeshFacts, type NoiseCase, type NoiseRow, type ScaleConfig, type ScaleHost, type ScaleResult } from './scaleSweep.ts';
import { scaleTargets } from './scaleDocument.ts';
import type { Settings } from '../settings/Settings.ts';
import './reportPage.css';

export interface CurvatureReportApi {
  run(sweep: keyof typeof SWEEPS): Promise<SweepResult>;
  /** E of the default settings patched by `patch`, at width x height, by the scale section's code (tests/e2e/scale.spec.ts). */
  strength(patch: Partial<Settings>, width: number, height: number): Promise<{ e: number; mesh: MeshFacts }>;
  /** Noise gain of a noisy surface at each of `variants` ([label, patch] beside the defaults), by the scale section's code. */
  noise(c: NoiseCase, variants: [string, Partial<Settings>][], width: number, height: number): Promise<NoiseRow[]>;
  /** A PNG data URL of the default settings patched by `patch` at width x height; with `noise`, of that noisy surface (scripts/scale-figure.mjs). */
  picture(patch: Partial<Settings>, width: number, height: number, noise?: NoiseCase): Promise<{ png: string; mesh: MeshFacts; settings: Settings }>;
  /** The curvature sweep alone (`config` over the full sweep's), and the lesson's figure of `surface` at `size` from it (scripts/lesson-figure.mjs). */
  lessonFigure(config: Partial<SweepConfig>, surface: string, size: [number, number], command: string): Promise<{ svg: string; csv: string; result: SweepResult }>;
  /** The scale section alone, `config` over the full sweep's (a probe of one part: the scan pair, say). */
  scale(config: Partial<ScaleConfig>): Promise<ScaleResult>;
  result: SweepResult | null;
  files(): { json: string; csv: string; html: string; markdown: string; pictureCsv: string; pictureMarkdown: string } | null;
  done: boolean;
  error: string | null;
}

declare global {
  interface Window {
    curvatureReport: CurvatureReportApi;
  }
}

const element = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const canvas = element<HTMLCanvasElement>('viewport');
const status = element<HTMLSpanElement>('status');
const progress = element<HTMLProgressElement>('progress');
const runButton = element<HTMLButtonElement>('run');
const sweepSelect = element<HTMLSelectElement>('sweep');
const downloads = element<HTMLSpanElement>('downloads');
const frame = element<HTMLIFrameElement>('result');

const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

function download(label: string, content: string, type: string, name: string): HTMLAnchorElement {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([content], { type }));
  link.download = name;
  link.textContent = label;
  return link;
}

function start(): void {
  const problem = checkWebGL2();
  const api: CurvatureReportApi = {
    result: null,
    done: false,
    error: problem,
    files: () => {
      const result = api.result;
      if (!result) return null;
      const picture = result.pictureQuality;
      return {
        json: JSON.stringify(result, null, 1), csv: reportCsv(result), html: reportHtml(result), markdown: reportMarkdownSummary(result),
        pictureCsv: picture ? pictureQualityCsv(picture) : '', pictureMarkdown: picture ? pictureQualityMarkdown(picture) : '',
      };
    },
    run: async () => {
      throw new Error(problem ?? 'not ready');
    },
    strength: async () => {
      throw new Error(problem ?? 'not ready');
    },
    picture: async () => {
      throw new Error(problem ?? 'not ready');
    },
    noise: async () => {
      throw new Error(problem ?? 'not ready');
    },
    lessonFigure: async () => {
      throw new Error(problem ?? 'not ready');
    },
    scale: async () => {
      throw new Error(problem ?? 'not ready');
    },
  };
  window.curvatureReport = api;
  if (problem) {
    status.textContent = problem;
    runButton.disabled = true;
    return;
  }
  const app = new ShadingApp(canvas, { ...DEFAULT_SETTINGS, model: 'sphere', mode: SWEEP_VIEW.mode });
  app.renderer.setPixelRatio(1);
  app.on('error', (message) => (status.textContent = message));
  const host = {
    app,
    async resize(width: number, height: number) {
      canvas.style.width = `${width}px`;
      canvas.style.height = `${height}px`;
      await nextFrame();
      await nextFrame();
      await app.ready();
    },
    onProgress(done: number, total: number, label: string) {
      progress.hidden = false;
      progress.value = total > 0 ? done / total : 1; // total 0: ?pictureOnly=1
      status.textContent = `${done} / ${total}: ${label}`;
    },
  };
  const query = new URLSearchParams(location.search);
  const modelsDir = query.get('modelsDir') ?? 'the models folder';
  const pictureHost: PictureQualityHost = {
    ...host,
    onProgress: (label) => (status.textContent = `picture quality: ${label}`),
    async loadScan(file) {
      let response: Response;
      try {
        response = await fetch(`shared-models/${encodeURIComponent(file)}`);
      } catch (error) {
        return `could not fetch shared-models/${file}: ${error instanceof Error ? error.message : String(error)}`;
      }
      if (!response.ok) return `not found in ${modelsDir} (shared-models/${file} answered ${response.status}; set MODELS_DIR to the folder of the scanned models)`;
      const mesh = parseObj(await response.text());
      await app.loadTriangles(file, mesh.positions, mesh.indices);
      return null;
    },
  };
  const fetchScan = async (file: string): Promise<{ text: string } | { problem: string }> => {
    try {
      const response = await fetch(`shared-models/${encodeURIComponent(file)}`);
      if (!response.ok) return { problem: `not found in ${modelsDir} (shared-models/${file} answered ${response.status}; set MODELS_DIR to the folder of the scanned models)` };
      return { text: await response.text() };
    } catch (error) {
      return { problem: `could not fetch shared-models/${file}: ${error instanceof Error ? error.message : String(error)}` };
    }
  };
  const scaleHost: ScaleHost = {
    ...host,
    onProgress: (label) => (status.textContent = label),
    fetchScan,
    async simplify(text, ratio) {
      const { MeshoptSimplifier } = await import('meshoptimizer/simplifier');
      await MeshoptSimplifier.ready;
      const mesh = parseObj(text);
      const target = 3 * Math.round((ratio * mesh.indices.length) / 3);
      // error 1 (the whole mesh): the triangle count alone decides where it stops
      const [simplified] = MeshoptSimplifier.simplify(mesh.indices, mesh.positions, 3, target, 1);
      return { positions: mesh.positions, full: mesh.indices, simplified };
    },
  };
  api.strength = async (patch, width, height) => {
    await host.resize(width, height);
    return measureStrength(app, patch, width, height);
  };
  api.noise = async (c, variants, width, height) => {
    await host.resize(width, height);
    const rows = await measureNoise(app, c, variants, width, height);
    await app.showBuiltinModel();
    return rows;
  };
  api.picture = async (patch, width, height, noise) => {
    await host.resize(width, height);
    if (noise) {
      const mesh = noisySurface(noise);
      await app.set({ ...DEFAULT_SETTINGS, left: {}, model: app.get().model, tessellation: app.get().tessellation });
      await app.loadTriangles(`${noise.surface} ${noise.tessellation / 1000}k, noise ${noise.amplitudePercent} %`, mesh.positions, mesh.indices);
      patch = { ...patch, model: app.get().model, tessellation: app.get().tessellation };
    }
    const { mesh } = await measureStrength(app, patch, width, height);
    return { png: await app.snapshot(), mesh, settings: app.get() };
  };
  api.lessonFigure = async (config, surface, [width, height], command) => {
    const result = await runSweep(host, { ...SWEEPS.full, ...config, name: config.name ?? 'lesson' });
    const svg = lessonFigureSvg(result, figureRows(result, surface, width, height), command);
    return { svg, csv: reportCsv(result), result };
  };
  api.scale = async (config) => {
    const result = await runScale(scaleHost, { ...SCALE_SWEEPS.full, ...config });
    result.targets = scaleTargets(result);
    return result;
  };
  api.run = async (name) => {
    runButton.disabled = true;
    api.done = false;
    try {
      const scaleOnly = query.get('scaleOnly') === '1';
      const config = query.get('pictureOnly') === '1' || scaleOnly ? { ...SWEEPS[name], surfaces: [] } : SWEEPS[name];
      const result = await runSweep(host, { ...SWEEPS.full, ...config, name: config.name ?? 'lesson' });
      if (!scaleOnly) result.pictureQuality = await runPictureQuality(pictureHost, PICTURE_QUALITY_SWEEPS[name]);
      result.scale = await runScale(scaleHost, SCALE_SWEEPS[name]);
      result.scale.targets = scaleTargets(result.scale);
      api.result = result;
      const files = api.files()!;
      frame.srcdoc = files.html;
      downloads.replaceChildren(
        download('results.json', files.json, 'application/json', 'results.json'),
        document.createTextNode(' '),
        download('results.csv', files.csv, 'text/csv', 'results.csv'),
        document.createTextNode(' '),
        download('report.html', files.html, 'text/html', 'report.html'),
        document.createTextNode(' '),
        download('picture-quality.csv', files.pictureCsv, 'text/csv', 'picture-quality.csv'),
      );
      status.textContent = `done in ${result.seconds.toFixed(0)} s on ${result.renderer}`;
      return result;
    } catch (error) {
      api.error = error instanceof Error ? error.message : String(error);
      status.textContent = `sweep failed: ${api.error}`;
      throw error;
    } finally {
      api.done = true;
      runButton.disabled = false;
      progress.hidden = true;
    }
  };
  runButton.addEventListener('click', () => void api.run(sweepSelect.value as keyof typeof SWEEPS).catch(() => undefined));
  const autorun = new URLSearchParams(location.search).get('autorun');
  if (autorun === 'tiny' || autorun === 'full') {
    sweepSelect.value = autorun;
    void app.ready().then(() => api.run(autorun)).catch(() => undefined);
  }
}

start();
