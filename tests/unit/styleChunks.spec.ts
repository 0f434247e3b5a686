/**
 * The styles' GLSL is included from their declarations (src/render/styleChunks.ts): each
 * style's variant reaches the chunks its folder names and the function of its colour,
 * shade<Style>, defined in them once. chunks/shadeSurface.glsl names no style's chunk or
 * function, so adding a style needs no edit there, and the GPU test kernel
 * (shaders/tests/fragment.glsl) and the fragment stage reach the same style code.
 */
import { test, expect } from '@playwright/test';
import { readdirSync, readFileSync } from 'node:fs';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { STYLES } from '../../src/modes/index.ts';
import { reachedChunks } from '../../src/render/includeReach.ts';
import { STYLE_CHUNKS_INCLUDE, styleChunkChain, styleDefine, styleFunction } from '../../src/render/styleChunks.ts';
import { shaderVariant } from '../../src/render/shaderVariant.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';

const shaders = resolve(dirname(fileURLToPath(import.meta.url)), '../../shaders');
const read = (name: string) => readFileSync(resolve(shaders, name), 'utf8');
const code = (source: string) => source.replace(/\/\/.*$/gm, '').replace(/\/\*[\s\S]*?\*\//g, '');
const chunks = new Map(
  readdirSync(resolve(shaders, 'chunks'))
    .filter((name) => name.endsWith('.glsl'))
    .map((name) => [`chunks/${name}`, read(`chunks/${name}`)]),
);
chunks.set(STYLE_CHUNKS_INCLUDE, styleChunkChain());

const entry = (name: string) =>
  new RegExp(`\\bvoid\\s+${name}\\s*\\(\\s*inout\\s+SurfaceShading\\s+\\w+\\s*,\\s*StyleInputs\\s+\\w+\\s*\\)`, 'g');

test('the defines and function names follow the style ids', () => {
  expect(styleDefine('screen-space-cavity')).toBe('STYLE_SCREEN_SPACE_CAVITY');
  expect(styleFunction('blinn-phong')).toBe('shadeBlinnPhong');
  expect(styleFunction('matcap')).toBe('shadeMatcap');
});

test("each style's chunks exist and define its colour function once", () => {
  expect(STYLES.length).toBeGreaterThanOrEqual(10);
  for (const style of STYLES) {
    expect(style.chunks.length, style.style).toBeGreaterThan(0);
    for (const chunk of style.chunks) expect(chunks.has(`chunks/${chunk}`), `${style.style}: chunks/${chunk}`).toBe(true);
    const definitions = style.chunks.flatMap((chunk) => [
      ...code(chunks.get(`chunks/${chunk}`)!).matchAll(entry(styleFunction(style.style))),
    ]);
    expect(definitions, `${style.style}: ${styleFunction(style.style)} in ${style.chunks.join(', ')}`).toHaveLength(1);
  }
});

test("a style's variant reaches its chunks and no other style's", () => {
  for (const style of STYLES) {
    const reached = reachedChunks(chunks.get(STYLE_CHUNKS_INCLUDE)!, { [styleDefine(style.style)]: '' }, chunks);
    const direct = [...reached].filter((name) => code(chunks.get(STYLE_CHUNKS_INCLUDE)!).includes(`"${name}"`));
    expect(direct.sort(), style.style).toEqual(style.chunks.map((chunk) => `chunks/${chunk}`).sort());
  }
  // without a style (the depth-gradient pass) none is included and shadeStyle() does nothing
  expect([...reachedChunks(chunks.get(STYLE_CHUNKS_INCLUDE)!, { PASS_DEPTH_GRADIENT: '' }, chunks)]).toEqual([]);
  expect(styleChunkChain()).toMatch(/#else\n#define shadeStyle\(surface, inputs\)\n#endif\n$/);
});

test('chunks/shadeSurface.glsl includes the chain once and names no style', () => {
  const body = code(read('chunks/shadeSurface.glsl'));
  expect(body.match(new RegExp(`#include\\s+"${STYLE_CHUNKS_INCLUDE}"`, 'g'))).toHaveLength(1);
  for (const style of STYLES) {
    expect(body, style.style).not.toMatch(new RegExp(`\\b${styleFunction(style.style)}\\b`));
    for (const chunk of style.chunks) expect(body, `${style.style}: ${chunk}`).not.toContain(`chunks/${chunk}`);
  }
});

test('the GPU test kernel and the fragment stage reach the same style chunks', () => {
  for (const style of STYLES) {
    const mode = style.modes[0].id as typeof DEFAULT_SETTINGS.mode;
    const { defines } = shaderVariant({ ...DEFAULT_SETTINGS, mode });
    const styleChunks = (source: string) =>
      [...reachedChunks(source, defines, chunks)].filter((name) => style.chunks.some((chunk) => name === `chunks/${chunk}`)).sort();
    const kernel = styleChunks(read('tests/fragment.glsl'));
    expect(kernel.length, style.style).toBe(style.chunks.length);
    expect(styleChunks(read('shading.frag.glsl')), style.style).toEqual(kernel);
  }
});
