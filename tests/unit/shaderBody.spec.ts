/**
 * The GPU test kernel runs the shading that ships: shaders/shading.frag.glsl and
 * shaders/tests/fragment.glsl both take their body from chunks/shadeSurface.glsl, and
 * neither holds a copy of any part of it. A hand copy in either file fails here.
 */
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const shaders = resolve(dirname(fileURLToPath(import.meta.url)), '../../shaders');
const read = (name: string) => readFileSync(resolve(shaders, name), 'utf8');
/** The source without comments, so a comment naming a function is not a call. */
const code = (source: string) => source.replace(/\/\/.*$/gm, '').replace(/\/\*[\s\S]*?\*\//g, '');

// What the body does: none of it may be called from the two files that include it.
const BODY_CALLS = [
  'sharpenNormal',
  'meanCurvature',
  'curvatureMapping',
  'expOfCurvatureMapping',
  'reflectanceScaling',
  'lambertShading',
  'blinnPhongShading',
  'toonShading',
  'goochShading',
  'divergingColor',
  'safeNormalize',
];

for (const file of ['shading.frag.glsl', 'tests/fragment.glsl']) {
  test(`${file} takes the shading body from chunks/shadeSurface.glsl and copies none of it`, () => {
    const source = code(read(file));
    expect(source.match(/#include\s+"chunks\/shadeSurface\.glsl"/g)).toHaveLength(1);
    expect(source).toMatch(/\bshadeSurface\(/);
    for (const name of BODY_CALLS) expect(source, `${file} calls ${name}() itself`).not.toMatch(new RegExp(`\\b${name}\\s*\\(`));
    for (const style of ['blinnPhong', 'toon', 'gooch', 'sharpening', 'reflectanceScaling']) {
      expect(source, `${file} includes chunks/${style}.glsl itself`).not.toContain(`chunks/${style}.glsl`);
    }
  });
}

test('the body chunk is where the styles are evaluated', () => {
  const body = code(read('chunks/shadeSurface.glsl'));
  for (const name of [
    'sharpenNormal',
    'meanCurvature',
    'curvatureMapping',
    'lambertShading',
    'blinnPhongShading',
    'toonShading',
    'goochShading',
    'divergingColor',
  ]) {
    expect(body).toMatch(new RegExp(`\\b${name}\\s*\\(`));
  }
});
