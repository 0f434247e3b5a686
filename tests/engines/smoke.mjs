// The cross-engine smoke tier: the same checks in each engine, through tests/engines/drivers.mjs.
// Each check records { name, ok, detail } or { name, skipped: reason }; a thrown error fails it.
import { writeFileSync } from 'node:fs';
import { MODE_IDS } from '../../scripts/modeIds.mjs';
import { WIDTH, HEIGHT } from './drivers.mjs';
import { decodeDataUrl, rgbAt, luma, modelStats, columnsDifference, differingFraction, colorDistance, isBackground } from './pixels.mjs';
import { icospherePly, ICOSPHERE_VERTICES, ICOSPHERE_TRIANGLES } from './icosphere.mjs';

/** Mean luminance of each mode may differ from Chromium's by this share. */
export const LUMA_TOLERANCE = 0.03;
const TOON_COLORS = ['#ffcc66', '#998033', '#66661a', '#331a1a'].map((hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)));

// ---- page functions (run in the page: no outer variables) ----

async function openedApp() {
  const until = Date.now() + 60_000;
  while (!window.shading) {
    if (Date.now() > until) throw new Error('window.shading never appeared');
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  const started = performance.now();
  await window.shading.ready();
  // the panel (and the status overlay) load after the first picture
  while (!document.querySelector('.lil-gui.lil-root')) {
    if (Date.now() > until) throw new Error('the panel never loaded');
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  const gl = document.createElement('canvas').getContext('webgl2');
  let byob;
  try {
    new Blob([new Uint8Array(1)]).stream().getReader({ mode: 'byob' }).releaseLock();
    byob = true;
  } catch {
    byob = false;
  }
  const navigation = performance.getEntriesByType('navigation')[0];
  return {
    readyMs: Math.round(performance.now() - (navigation ? navigation.startTime : 0)),
    waitedMs: Math.round(performance.now() - started),
    renderer: gl ? gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info')?.UNMASKED_RENDERER_WEBGL ?? gl.RENDERER) : null,
    extensions: gl ? gl.getSupportedExtensions() : [],
    byob,
    canvas: [document.getElementById('viewport').clientWidth, document.getElementById('viewport').clientHeight],
  };
}

/** The performance marks once those awaited are there, or after 20 s (compileAsync may settle after ready()). */
async function startupMarks(awaited) {
  const names = () => performance.getEntriesByType('mark').map((mark) => mark.name);
  const until = Date.now() + 20_000;
  while (!awaited.every((name) => names().includes(name)) && Date.now() < until) await new Promise((resolve) => setTimeout(resolve, 50));
  return names();
}

async function setAndSnapshot(patch) {
  await window.shading.set(patch);
  await window.shading.ready();
  return window.shading.snapshot();
}

async function probeAndMeasure(x, y) {
  const reading = await window.shading.probe(x, y);
  const image = await window.shading.measure('curvature', 200, 150);
  let sum = 0,
    count = 0,
    min = Infinity,
    max = -Infinity;
  for (let i = 0; i < image.data.length; i += 4) {
    if (image.data[i + 3] < 0.5) continue;
    const k = image.data[i];
    sum += k;
    count++;
    min = Math.min(min, k);
    max = Math.max(max, k);
  }
  return { reading, measured: { width: image.width, height: image.height, covered: count, mean: sum / count, min, max } };
}

async function dropFile(name, base64) {
  const status = () => Number(document.querySelector('.model-status')?.dataset.loads ?? 0);
  const before = status();
  const shown = () => [...document.querySelectorAll('.status-message')].map((m) => m.textContent);
  const earlier = new Set(shown());
  const transfer = new DataTransfer();
  transfer.items.add(new File([Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))], name));
  const target = document.getElementById('viewport');
  for (const type of ['dragenter', 'dragover', 'drop'])
    target.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: transfer }));
  const until = Date.now() + 60_000;
  while (status() <= before) {
    if (Date.now() > until) throw new Error('the dropped file never finished loading');
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  await window.shading.ready();
  return {
    info: window.shading.modelInfo(),
    modelStatus: document.querySelector('.model-status').textContent,
    messages: shown().filter((m) => !earlier.has(m)),
    snapshot: await window.shading.snapshot(),
  };
}

async function loseAndRestore() {
  const canvas = document.getElementById('viewport');
  const lose = canvas.getContext('webgl2').getExtension('WEBGL_lose_context');
  if (!lose) return { supported: false };
  const restored = new Promise((resolve) => canvas.addEventListener('webglcontextrestored', resolve, { once: true }));
  lose.loseContext(); // the app asks for the context back itself
  const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error('no webglcontextrestored in 30 s')), 30_000));
  await Promise.race([restored, timeout]);
  await window.shading.ready();
  return {
    supported: true,
    messages: [...document.querySelectorAll('.status-message')].map((m) => m.textContent),
    snapshot: await window.shading.snapshot(),
  };
}

async function driveEmbed() {
  const until = Date.now() + 60_000;
  const host = () => window.embedHost;
  while (!host() || !host().events.some((event) => event.type === 'ready')) {
    if (Date.now() > until) throw new Error('the embed never sent ready');
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  const before = await host().send({ type: 'get' });
  const first = await host().send({ type: 'snapshot' });
  const set = await host().send({ type: 'set', patch: { mode: 'gooch' } });
  const second = await host().send({ type: 'snapshot' });
  const malformed = await host().send({ type: 'no-such-type' });
  return { before: before.value.mode, after: set.value.mode, first: first.value, second: second.value, malformed };
}

// ---- the checks ----

/** `reference`: Chromium's mean luma per mode, or null when this run is Chromium's. */
export async function runSmoke(engine, { appUrl, hostUrl, screenshotDir, reference }) {
  const results = [];
  const lumas = {};
  const check = async (name, body) => {
    try {
      const outcome = await body();
      if (outcome && outcome.skipped) results.push({ name, skipped: outcome.skipped });
      else results.push({ name, ok: outcome.ok, detail: outcome.detail });
    } catch (error) {
      results.push({ name, ok: false, detail: String(error && error.message ? error.message : error) });
    }
  };
  const snap = async (patch) => decodeDataUrl(await engine.run(setAndSnapshot, patch));

  // the default scene to ready()
  let opened = null;
  await check('default scene: ready()', async () => {
    await engine.open(appUrl);
    opened = await engine.run(openedApp);
    writeFileSync(`${screenshotDir}/${engine.name}-default.png`, await engine.screenshot());
    const picture = await snap({});
    const stats = modelStats(picture);
    const sized = picture.width === WIDTH && picture.height === HEIGHT;
    return {
      ok: sized && stats.coverage > 0.1 && engine.errors.length === 0,
      detail: `ready ${opened.readyMs} ms after navigation; ${picture.width}x${picture.height}; model covers ${(100 * stats.coverage).toFixed(1)} %; ${opened.renderer}; errors: ${engine.errors.length ? engine.errors.join(' | ') : 'none'}`,
    };
  });
  if (!opened) return { results, lumas, opened };
  const has = (extension) => opened.extensions.includes(extension);

  // KHR_parallel_shader_compile: compileAsync where present, else the linking task and a 1-pixel first draw
  await check('start-up programs: the path for KHR_parallel_shader_compile', async () => {
    const parallel = has('KHR_parallel_shader_compile');
    const marks = await engine.run(startupMarks, ['shading: programs compiled', ...(parallel ? [] : ['shading: programs drawn'])]);
    const compiled = marks.includes('shading: programs compiled');
    const drawn = marks.includes('shading: programs drawn');
    return {
      ok: compiled && drawn === !parallel,
      detail: `${parallel ? 'has it: compileAsync' : 'lacks it: linked in a task, drawn into 1 pixel'}; marks: compiled ${compiled}, 1-pixel draw ${drawn}`,
    };
  });

  // every mode on the default model: mean luminance against Chromium's
  const bumpy = new Map();
  for (const mode of MODE_IDS) {
    await check(`mode ${mode}: mean luminance${reference ? ' within 3 % of Chromium' : ''}`, async () => {
      const picture = await snap({ mode });
      bumpy.set(mode, picture);
      const { meanLuma, coverage } = modelStats(picture);
      lumas[mode] = meanLuma;
      if (!reference) return { ok: coverage > 0.1 && meanLuma > 1, detail: `luma ${meanLuma.toFixed(2)} (the reference)` };
      const base = reference[mode];
      if (base === undefined) return { ok: false, detail: `luma ${meanLuma.toFixed(2)}; Chromium has no value to compare with` };
      const off = (meanLuma - base) / base;
      return {
        ok: Math.abs(off) <= LUMA_TOLERANCE && coverage > 0.1,
        detail: `luma ${meanLuma.toFixed(2)}, Chromium ${base.toFixed(2)} (${off >= 0 ? '+' : ''}${(100 * off).toFixed(2)} %)`,
      };
    });
  }

  // split and difference views, against the single pictures just taken
  const plain = bumpy.get('blinn-phong');
  const enhanced = bumpy.get('enhanced-blinn-phong');
  await check('split view: plain left of the divider, enhanced right', async () => {
    const split = await snap({ mode: 'enhanced-blinn-phong', compare: 'split', splitPosition: 0.5 });
    const divider = Math.round(split.width * 0.5);
    const left = columnsDifference(split, plain, 0, divider - 2);
    const right = columnsDifference(split, enhanced, divider + 2, split.width);
    const leftIsEnhanced = columnsDifference(split, enhanced, 0, divider - 2);
    return {
      ok: left <= 2 && right <= 2 && leftIsEnhanced > 20,
      detail: `left vs Blinn-Phong ${left}, right vs enhanced ${right}, left vs enhanced ${leftIsEnhanced} (largest channel differences)`,
    };
  });
  await check('difference view: red where the enhanced side is brighter, blue where darker', async () => {
    const difference = await snap({ compare: 'difference' });
    let brighter = 0,
      red = 0,
      darker = 0,
      blue = 0;
    for (let y = 0; y < difference.height; y++) {
      for (let x = 0; x < difference.width; x++) {
        const d = luma(rgbAt(enhanced, x, y)) - luma(rgbAt(plain, x, y));
        const [r, , b] = rgbAt(difference, x, y);
        if (d > 40) {
          brighter++;
          if (r > b + 30) red++;
        } else if (d < -40) {
          darker++;
          if (b > r + 30) blue++;
        }
      }
    }
    const corner = rgbAt(difference, 5, 5);
    const grey = colorDistance(corner, [corner[0], corner[0], corner[0]]) <= 3;
    return {
      ok: brighter > 200 && darker > 200 && red >= 0.95 * brighter && blue >= 0.95 * darker && grey,
      detail: `red at ${red} of ${brighter} brighter pixels, blue at ${blue} of ${darker} darker; background ${corner.join(',')}`,
    };
  });
  await engine.run(setAndSnapshot, { compare: 'off' });

  // a pixel fact per mode on a sphere: the light comes from the upper right (azimuth 27, elevation 42)
  const sphereModes = new Map();
  await engine.run(setAndSnapshot, { model: 'sphere', mode: 'lambert', curvatureRange: 2 });
  for (const mode of MODE_IDS) sphereModes.set(mode, await snap({ mode }));
  const { box } = modelStats(sphereModes.get('lambert'));
  const cx = (box.x0 + box.x1) / 2,
    cy = (box.y0 + box.y1) / 2,
    radius = (box.x1 - box.x0 + box.y1 - box.y0) / 4;
  const toLight = [Math.sin((27 * Math.PI) / 180) * Math.cos((42 * Math.PI) / 180), Math.sin((42 * Math.PI) / 180)];
  const norm = Math.hypot(...toLight);
  const at = (t) => [cx + (t * radius * toLight[0]) / norm, cy - (t * radius * toLight[1]) / norm];
  const lit = at(0.85),
    unlit = at(-0.8);
  const sample = (mode, [x, y]) => rgbAt(sphereModes.get(mode), x, y);
  const show = (rgb) => `(${rgb.join(',')})`;
  const litBrighter = (mode, margin) => () => {
    const a = sample(mode, lit),
      b = sample(mode, unlit);
    return { ok: luma(a) > luma(b) + margin, detail: `lit side ${show(a)}, unlit side ${show(b)}` };
  };
  const toonBands = (mode) => () => {
    const band = (rgb) => TOON_COLORS.findIndex((c) => colorDistance(c, rgb) <= 3);
    const a = sample(mode, lit),
      b = sample(mode, unlit);
    return {
      ok: band(a) >= 0 && band(b) > band(a),
      detail: `lit ${show(a)} is toon colour ${band(a) + 1}, unlit ${show(b)} colour ${band(b) + 1}`,
    };
  };
  const warmCool = (mode) => () => {
    const a = sample(mode, lit),
      b = sample(mode, unlit);
    return { ok: a[0] > a[2] + 30 && b[2] > b[0] + 30, detail: `lit ${show(a)} warm, unlit ${show(b)} cool` };
  };
  const facingCamera = (mode) => () => {
    const c = sample(mode, [cx, cy]);
    return { ok: Math.abs(c[0] - c[1]) <= 3 && c[2] >= 250 && c[2] > c[0] + 50, detail: `centre ${show(c)}: n = (0, 0, 1)` };
  };
  const convex = (mode) => () => {
    const c = sample(mode, [cx, cy]);
    return { ok: c[0] > c[2] + 30, detail: `centre ${show(c)}: red, k > 0 on a sphere` };
  };
  const facts = {
    lambert: litBrighter('lambert', 60),
    'blinn-phong': litBrighter('blinn-phong', 60),
    'enhanced-blinn-phong': litBrighter('enhanced-blinn-phong', 60),
    toon: toonBands('toon'),
    'enhanced-toon': toonBands('enhanced-toon'),
    gooch: warmCool('gooch'),
    'enhanced-gooch': warmCool('enhanced-gooch'),
    normal: facingCamera('normal'),
    'enhanced-normal': facingCamera('enhanced-normal'),
    curvature: convex('curvature'),
    'enhanced-curvature': convex('enhanced-curvature'),
    // a sphere has no detail finer than sigma: n_s follows n, and the mask n - n_s is grey on both sides
    mask: () => {
      const points = [[cx, cy], lit, unlit].map((p) => sample('mask', p));
      return {
        ok: points.every((rgb) => rgb.every((v) => Math.abs(v - 128) <= 8)),
        detail: `centre ${show(points[0])}, lit side ${show(points[1])}, unlit side ${show(points[2])}: grey, no mask`,
      };
    },
    // the painted sphere is fixed to the view: its centre colour (#d9c2a7) where n faces the camera, darker towards the rim
    matcap: () => {
      const [centre, side] = [sample('matcap', [cx, cy]), sample('matcap', unlit)];
      return {
        ok: centre.every((v, i) => Math.abs(v - [217, 194, 167][i]) <= 4) && luma(side) < luma(centre) - 40,
        detail: `centre ${show(centre)} (the centre colour (217,194,167)), at 0.8 of the radius ${show(side)}`,
      };
    },
    'radiance-scaling': litBrighter('radiance-scaling', 60),
    'screen-space-cavity': litBrighter('screen-space-cavity', 60),
    // the light of each scale lies in the tangent plane of the next coarser one: a sphere's overall shading is gone
    'exaggerated-shading': () => {
      const contrast = (mode) => luma(sample(mode, lit)) - luma(sample(mode, unlit));
      const [exaggerated, lambert] = [contrast('exaggerated-shading'), contrast('lambert')];
      return {
        ok: Math.abs(exaggerated) < 0.3 * lambert,
        detail: `lit-unlit contrast ${exaggerated.toFixed(1)} against Lambert's ${lambert.toFixed(1)} (lit ${show(sample('exaggerated-shading', lit))})`,
      };
    },
  };
  for (const mode of MODE_IDS) {
    await check(`mode ${mode}: pixel fact on a sphere`, async () => {
      if (!facts[mode]) return { ok: false, detail: 'no pixel fact written for this mode' };
      return facts[mode]();
    });
  }

  await check("probe and measure('curvature') on the sphere", async () => {
    const { reading, measured } = await engine.run(probeAndMeasure, cx, cy);
    const probeOk = reading && reading.covered && reading.normal[2] > 0.999 && Math.abs(reading.curvatureOfNormal - 1) < 0.1;
    const measureOk = measured.covered > 1000 && Math.abs(measured.mean - 1) < 0.05;
    return {
      ok: Boolean(probeOk && measureOk),
      detail: `probe n.z ${reading?.normal[2].toFixed(4)}, k ${reading?.curvatureOfNormal.toFixed(3)}; measure ${measured.width}x${measured.height}, mean k ${measured.mean.toFixed(3)} over ${measured.covered} px (${measured.min.toFixed(2)}..${measured.max.toFixed(2)})`,
    };
  });

  await check('context loss and restore', async () => {
    const before = sphereModes.get(MODE_IDS[MODE_IDS.length - 1]);
    const outcome = await engine.run(loseAndRestore);
    if (!outcome.supported) return { skipped: `WEBGL_lose_context missing in ${engine.name}` };
    const after = decodeDataUrl(outcome.snapshot);
    const changed = differingFraction(before, after, 2);
    const said = outcome.messages.some((m) => /context was lost/.test(m));
    return { ok: changed < 0.001 && said, detail: `${(100 * changed).toFixed(3)} % of pixels changed; message shown: ${said}` };
  });

  await check(`file load: a binary PLY dropped on the view (${opened.byob ? 'BYOB reader' : 'no BYOB reader: copying path'})`, async () => {
    const outcome = await engine.run(dropFile, 'icosphere.ply', icospherePly().toString('base64'));
    const stats = modelStats(decodeDataUrl(outcome.snapshot));
    const { vertexCount: vertices, triangleCount: triangles } = outcome.info;
    return {
      ok:
        vertices === ICOSPHERE_VERTICES &&
        triangles === ICOSPHERE_TRIANGLES &&
        stats.coverage > 0.05 &&
        outcome.messages.length === 0 &&
        /icosphere\.ply/.test(outcome.modelStatus),
      detail: `${vertices} vertices, ${triangles} triangles (want ${ICOSPHERE_VERTICES}, ${ICOSPHERE_TRIANGLES}); covers ${(100 * stats.coverage).toFixed(1)} %; "${outcome.modelStatus.trim()}"; new messages: ${outcome.messages.join(' | ') || 'none'}`,
    };
  });

  await check('no uncaught errors in the app page', async () => ({
    ok: engine.errors.length === 0,
    detail: engine.errors.length ? engine.errors.join(' | ').slice(0, 600) : 'none',
  }));

  await check('embed driven by postMessage from another origin', async () => {
    await engine.open(hostUrl);
    const outcome = await engine.run(driveEmbed);
    const first = decodeDataUrl(outcome.first),
      second = decodeDataUrl(outcome.second);
    const changed = differingFraction(first, second, 8);
    const stats = modelStats(second);
    const corner = rgbAt(second, 0, 0);
    return {
      ok:
        outcome.before === 'enhanced-blinn-phong' &&
        outcome.after === 'gooch' &&
        outcome.malformed.type === 'error' &&
        second.width === 480 &&
        second.height === 360 &&
        stats.coverage > 0.05 &&
        changed > 0.05 &&
        isBackground(corner),
      detail: `mode ${outcome.before} -> ${outcome.after}; snapshot ${second.width}x${second.height}, ${(100 * changed).toFixed(1)} % changed; malformed message: ${outcome.malformed.type}`,
    };
  });

  return { results, lumas, opened };
}
