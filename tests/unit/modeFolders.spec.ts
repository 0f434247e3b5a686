/**
 * A mode is one folder (issue 27): a style's mode ids, its style id, its parameters' keys,
 * its #define (STYLE_<STYLE>) and its GLSL colour (shade<Style>) are named only in its folder
 * (src/modes/<style>/), its GLSL chunks (shaders/chunks/<styleInCamelCase>*.glsl and those its
 * mode.ts declares), and the registries that list the folders. The files that still name an
 * older style from outside are listed in KNOWN, and the list may only shrink: a new file
 * naming a style, or a new style named anywhere outside its folder, fails.
 */
import { test, expect } from '@playwright/test';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { STYLES } from '../../src/modes/index.ts';
import { STYLE_TEXTS } from '../../src/modes/texts.ts';
import { styleDefine, styleFunction } from '../../src/render/styleChunks.ts';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const filesUnder = (folder: string, ending: RegExp): string[] =>
  readdirSync(join(root, folder), { recursive: true, encoding: 'utf8' })
    .filter((name) => ending.test(name))
    .map((name) => `${folder}/${name}`);
const sources = [...filesUnder('src', /\.ts$/), ...filesUnder('shaders', /\.glsl$/)];

/**
 * The registries: the folder lists, written from src/modes/folders.txt (scripts/modeIndex.mjs;
 * the styles' #include chain is written from them, src/render/styleChunks.ts).
 */
const REGISTRIES = ['src/modes/index.ts', 'src/modes/texts.ts'];

// 'normal' and 'curvature' are also a measurement's and an attribute's names: found only as a mode (mode: 'normal')
const AMBIGUOUS_IDS = new Set(['normal', 'curvature']);

const camel = (id: string) => id.replace(/-([a-z])/g, (_, letter: string) => letter.toUpperCase());

/**
 * Files outside their folder that still name an older style, each for a reason (the list may
 * only shrink; the figures' rows and columns, the probe's delta and the inputs of the mask view
 * now come from the folders: src/settings/comparedModes.ts, PROBE_DELTA, readsNormals):
 * - a choice of its file, not a fact of the style: the default mode (parameters/model.ts, a
 *   public contract), a preset's two sides (presets.ts' teaching view), the reports'
 *   measurements (the picture-quality crawl and the scale sweep measure Blinn-Phong, the hard
 *   edges are read from the normal view's colours, the curvature sweep shows the curvature
 *   view), and the exaggerated-shading fallback to Lambert until its scale normals exist
 *   (VariantChooser.ts);
 * - exaggerated shading's scale normals, the one style with vertex code and per-scale
 *   attributes: the vertex stage includes its chunk, and the variant, its chooser and the
 *   declaration's doc read its count and sigma_0 (shaderVariant.ts, VariantChooser.ts,
 *   modeDeclaration.ts); the v=1 links gave sigma_0 in edge lengths (legacyLink.ts,
 *   urlState.ts: a frozen format);
 * - a word that is also someone else's name: three.js's MeshPhongMaterial `shininess` in the
 *   bench floors, and the shared Blinn lobe (specularLobe.glsl) that reads shininess for
 *   Blinn-Phong, toon and Gooch alike.
 */
const KNOWN: Record<string, readonly string[]> = {
  lambert: ['src/app/VariantChooser.ts'],
  'blinn-phong': [
    'src/bench/bigMeshFloorPage.ts',
    'src/bench/floorPage.ts',
    'src/report/pictureQualityDocument.ts',
    'src/report/pictureQualitySweep.ts',
    'src/report/scaleSweep.ts',
    'src/settings/presets.ts',
    'src/settings/parameters/model.ts',
    'shaders/chunks/specularLobe.glsl',
  ],
  'normal-view': ['src/report/pictureQualitySweep.ts'],
  'curvature-view': ['src/report/sweep.ts'],
  'radiance-scaling': ['src/settings/presets.ts'],
  'exaggerated-shading': [
    'src/app/VariantChooser.ts',
    'src/app/legacyLink.ts',
    'src/modes/modeDeclaration.ts',
    'src/render/shaderVariant.ts',
    'src/settings/urlState.ts',
    'shaders/shading.vert.glsl',
  ],
};

const quotedAs = (id: string) => new RegExp(`['"\`]${id}['"\`]`);
// an ambiguous id counts where it is a mode's value: mode: 'curvature', mode === 'normal'
const modeValue = (id: string) => new RegExp(`\\bmode\\s*(?::|===|!==)\\s*['"\`]${id}['"\`]`);
const word = (name: string) => new RegExp(`\\b${name}\\b`);

function namesOf(style: (typeof STYLES)[number]): { patterns: [string, RegExp][]; keys: string[] } {
  const ids = [...new Set([style.style, ...style.modes.map((mode) => mode.id)])];
  const patterns: [string, RegExp][] = [
    ...ids.map((id): [string, RegExp] => [id, AMBIGUOUS_IDS.has(id) ? modeValue(id) : quotedAs(id)]),
    [styleDefine(style.style), word(styleDefine(style.style))],
    [styleFunction(style.style), word(styleFunction(style.style))],
  ];
  return { patterns, keys: Object.keys(style.parameters) };
}

const inFolderOf = (file: string, style: string) =>
  file.startsWith(`src/modes/${style}/`) ||
  file.startsWith(`shaders/chunks/${camel(style)}`) ||
  STYLES.find((declared) => declared.style === style)!.chunks.some((chunk) => file === `shaders/chunks/${chunk}`) ||
  REGISTRIES.includes(file);

/** A parameter key may also be named by the styles that read it (their texts' `uses`), in their folders and chunks. */
const readers = (key: string): string[] => STYLE_TEXTS.filter((texts) => texts.uses?.includes(key)).map((texts) => texts.style);

function filesNaming(style: (typeof STYLES)[number]): Map<string, string[]> {
  const { patterns, keys } = namesOf(style);
  const found = new Map<string, string[]>();
  for (const file of sources.filter((file) => !inFolderOf(file, style.style))) {
    const text = readFileSync(join(root, file), 'utf8');
    const named = [
      ...patterns.filter(([, pattern]) => pattern.test(text)).map(([name]) => name),
      ...keys.filter((key) => !readers(key).some((reader) => inFolderOf(file, reader)) && word(key).test(text)),
    ];
    if (named.length > 0) found.set(file, named);
  }
  return found;
}

test('every style folder declares its modes and parameters, and its folder is named after its style', () => {
  expect(STYLES.length).toBeGreaterThanOrEqual(10);
  const folders = readdirSync(join(root, 'src/modes'), { withFileTypes: true }).filter((entry) => entry.isDirectory());
  expect(folders.map((entry) => entry.name).sort()).toEqual(STYLES.map((style) => style.style).sort());
});

test("a style's ids and parameter keys are named only in its folder, its chunks and the registries (the older styles' remaining files listed)", () => {
  const problems: string[] = [];
  for (const style of STYLES) {
    const found = filesNaming(style);
    const known = KNOWN[style.style] ?? [];
    for (const [file, names] of found)
      if (!known.includes(file)) problems.push(`${file} names ${style.style}'s ${names.join(', ')} outside src/modes/${style.style}/`);
    for (const file of known) if (!found.has(file)) problems.push(`${file} no longer names ${style.style}: take it off KNOWN`);
  }
  expect(problems).toEqual([]);
});

const styleNamed = (id: string) => STYLES.find((style) => style.style === id)!;
const seenIn = (id: string) => (text: string) =>
  namesOf(styleNamed(id))
    .patterns.filter(([, pattern]) => pattern.test(text))
    .map(([name]) => name);

test('the scan sees a name outside its folder (it can fail)', () => {
  const seen = seenIn('matcap');
  expect(seen("mode: 'matcap'")).toEqual(['matcap']);
  expect(seen('#ifdef STYLE_MATCAP\n  shadeMatcap(surface, inputs);')).toEqual(['STYLE_MATCAP', 'shadeMatcap']);
  expect(namesOf(styleNamed('matcap')).keys.some((key) => word(key).test('uniform vec3 matcapRim;'))).toBe(true);
  expect(seenIn('normal-view')("app.set({ mode: 'normal' })")).toEqual(['normal']);
  expect(seenIn('normal-view')("setAttribute('normal', ...)")).toEqual([]);
  // and the older styles' listed files are found by the same scan
  expect(filesNaming(styleNamed('exaggerated-shading')).has('src/app/legacyLink.ts')).toBe(true);
});
