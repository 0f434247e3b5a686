/**
 * includeReach.ts decides which shader chunks a variant's defines can reach, so that the
 * first download carries only the default scene's (issue 14). Checked on small sources
 * with known answers, then on the real shaders: the default scene's variants reach only
 * the chunks src/render/shaderSource.ts loads at once, and the other modes reach theirs.
 */
import { test, expect } from '@playwright/test';
import { readdirSync, readFileSync } from 'node:fs';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { reachedChunks } from '../../src/render/includeReach.ts';
import { shaderVariant } from '../../src/render/shaderVariant.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';
import { MODE_IDS, plainCounterpart, styleOf } from '../../src/settings/modes.ts';
import { CURVATURE_METHODS } from '../../src/settings/Settings.ts';
import { STYLE_CHUNKS_INCLUDE, styleChunkChain } from '../../src/render/styleChunks.ts';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const chunkNames = readdirSync(resolve(root, 'shaders/chunks')).filter((f) => f.endsWith('.glsl'));
const allChunks = new Map(chunkNames.map((f) => [`chunks/${f}`, readFileSync(resolve(root, 'shaders/chunks', f), 'utf8')]));
// the styles' includes, written from their declarations (shaderSource.ts sets it with the first chunks)
allChunks.set(STYLE_CHUNKS_INCLUDE, styleChunkChain());
const stage = (name: string) => readFileSync(resolve(root, 'shaders', name), 'utf8');
const reachedBoth = (defines: Record<string, string>, chunks: ReadonlyMap<string, string> = allChunks) =>
  new Set([...reachedChunks(stage('shading.vert.glsl'), defines, chunks), ...reachedChunks(stage('shading.frag.glsl'), defines, chunks)]);

const tiny = new Map([
  ['chunks/a.glsl', 'float a;\n#include "chunks/c.glsl"\n'],
  ['chunks/b.glsl', 'float b;\n'],
  ['chunks/c.glsl', 'float c;\n'],
  ['chunks/d.glsl', 'float d;\n'],
]);
const source = [
  '#if defined(A) && !defined(B)',
  '#include "chunks/a.glsl"',
  '#elif defined(B) || defined(C)',
  '#include "chunks/b.glsl"',
  '#else',
  '#ifdef D',
  '#include "chunks/d.glsl"',
  '#endif',
  '#endif',
].join('\n');

test('the branches taken decide the chunks reached, nested includes too', () => {
  expect([...reachedChunks(source, { A: '' }, tiny)].sort()).toEqual(['chunks/a.glsl', 'chunks/c.glsl']);
  expect([...reachedChunks(source, { A: '', B: '' }, tiny)]).toEqual(['chunks/b.glsl']);
  expect([...reachedChunks(source, { C: '' }, tiny)]).toEqual(['chunks/b.glsl']);
  expect([...reachedChunks(source, { D: '' }, tiny)]).toEqual(['chunks/d.glsl']);
  expect([...reachedChunks(source, {}, tiny)]).toEqual([]);
});

test('a condition it cannot read, or a name a source defines, keeps every branch reachable', () => {
  const unreadable = '#if COUNT > 1\n#include "chunks/a.glsl"\n#else\n#include "chunks/b.glsl"\n#endif\n';
  expect([...reachedChunks(unreadable, { COUNT: '2' }, tiny)].sort()).toEqual(['chunks/a.glsl', 'chunks/b.glsl', 'chunks/c.glsl']);
  const selfDefined = '#define LOCAL\n#ifndef LOCAL\n#include "chunks/a.glsl"\n#endif\n';
  expect([...reachedChunks(selfDefined, {}, tiny)].sort()).toEqual(['chunks/a.glsl', 'chunks/c.glsl']);
});

test('a reachable chunk that is not loaded is reported, not followed', () => {
  const partial = new Map([...tiny].filter(([name]) => name !== 'chunks/a.glsl'));
  expect([...reachedChunks(source, { A: '' }, partial)]).toEqual(['chunks/a.glsl']);
});

// the chunks shaderSource.ts globs eagerly, read from its source
const initialChunks = [
  ...readFileSync(resolve(root, 'src/render/shaderSource.ts'), 'utf8')
    .split('const INITIAL_CHUNKS')[1]
    .split(')')[0]
    .matchAll(/'\.\.\/\.\.\/shaders\/(chunks\/[\w.]+\.glsl)'/g),
].map((m) => m[1]);
initialChunks.push(STYLE_CHUNKS_INCLUDE);

test("the default scene's variants reach only the chunks loaded at once, with or without the others loaded", () => {
  expect(initialChunks.length).toBeGreaterThan(3);
  const initial = new Map([...allChunks].filter(([name]) => initialChunks.includes(name)));
  const s = DEFAULT_SETTINGS;
  // what ShadingApp draws first: plain until n_s, the shape operator until the vertex curvatures, then the mode
  for (const settings of [{ ...s, mode: plainCounterpart(s.mode) }, { ...s, curvatureMethod: 'shape-operator' as const }, s]) {
    const { defines, key } = shaderVariant(settings);
    for (const chunks of [allChunks, initial]) for (const name of reachedBoth(defines, chunks)) expect(initialChunks, key).toContain(name);
  }
});

test('every other mode and estimator reaches the chunks of its style', () => {
  // the chunks each folder declares (mode.ts)
  const chunksOf = (mode: (typeof MODE_IDS)[number]) => styleOf(mode).chunks.map((chunk) => `chunks/${chunk}`);
  for (const mode of MODE_IDS)
    for (const name of chunksOf(mode)) expect([...reachedBoth(shaderVariant({ ...DEFAULT_SETTINGS, mode }).defines)], mode).toContain(name);
  expect([...reachedBoth(shaderVariant({ ...DEFAULT_SETTINGS, mode: 'exaggerated-shading' }).defines)]).toContain(
    'chunks/exaggeratedShadingVertex.glsl',
  );
  expect([...reachedBoth(shaderVariant(DEFAULT_SETTINGS, 'probe').defines)]).toContain('chunks/pixelProbe.glsl');
  expect([...reachedBoth(shaderVariant({ ...DEFAULT_SETTINGS, curvatureMethod: 'hessian' }).defines)]).toContain(
    'chunks/normalBuffer.glsl',
  );
  const analytic = shaderVariant(DEFAULT_SETTINGS, 'curvature', { analyticSurface: 'sphere' });
  expect([...reachedBoth(analytic.defines)]).toContain('chunks/analyticCurvature.glsl');
  // no estimator of the enhanced default mode reaches a style of another mode
  for (const curvatureMethod of CURVATURE_METHODS)
    for (const name of MODE_IDS.flatMap(chunksOf).filter((name) => !initialChunks.includes(name)))
      expect([...reachedBoth(shaderVariant({ ...DEFAULT_SETTINGS, curvatureMethod }).defines)]).not.toContain(name);
});
