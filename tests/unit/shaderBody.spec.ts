/**
 * The GPU test kernel runs the shading that ships: shaders/shading.frag.glsl and
 * shaders/tests/fragment.glsl both take their body from chunks/shadeSurface.glsl, and
 * neither holds a copy of any part of it. A hand copy in either file fails here.
 */
import { test, expect } from '@playwright/test';
import { readdirSync, readFileSync } from 'node:fs';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const shaders = resolve(dirname(fileURLToPath(import.meta.url)), '../../shaders');
const read = (name: string) => readFileSync(resolve(shaders, name), 'utf8');
/** The source without comments, so a comment naming a function is not a call. */
const code = (source: string) => source.replace(/\/\/.*$/gm, '').replace(/\/\*[\s\S]*?\*\//g, '');

// What the body does: none of it may be called from the two files that include it.
const BODY_CALLS = [
  'sharpenNormal',
  'vertexSharpenedNormal',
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
    const allowed = file === 'tests/fragment.glsl' ? ['vertexSharpenedNormal'] : [];
    for (const name of BODY_CALLS.filter((call) => !allowed.includes(call)))
      expect(source, `${file} calls ${name}() itself`).not.toMatch(new RegExp(`\\b${name}\\s*\\(`));
    for (const style of ['blinnPhong', 'toon', 'gooch', 'sharpening', 'reflectanceScaling']) {
      expect(source, `${file} includes chunks/${style}.glsl itself`).not.toContain(`chunks/${style}.glsl`);
    }
  });
}

test("the body chunk is where the styles are evaluated, each by its own chunks' shade<Style>()", () => {
  const body = code(read('chunks/shadeSurface.glsl'));
  for (const name of ['meanCurvature', 'curvatureMapping', 'shadeStyle']) expect(body).toMatch(new RegExp(`\\b${name}\\s*\\(`));
  // the styles' colours are their chunks' (tests/unit/styleChunks.spec.ts)
  for (const [name, chunk] of [
    ['lambertShading', 'blinnPhong'],
    ['blinnPhongShading', 'blinnPhong'],
    ['toonShading', 'toon'],
    ['goochShading', 'gooch'],
    ['divergingColor', 'curvatureView'],
  ])
    expect(code(read(`chunks/${chunk}.glsl`)), `chunks/${chunk}.glsl calls ${name}()`).toMatch(new RegExp(`\\b${name}\\s*\\(`));
});

test("n' is formed once, by chunks/sharpening.glsl, for the vertex stage and the test kernel alike", () => {
  const vertex = code(read('shading.vert.glsl'));
  const kernel = code(read('tests/fragment.glsl'));
  const sharpening = code(read('chunks/sharpening.glsl'));
  expect(sharpening).toMatch(/vec3 vertexSharpenedNormal\([^)]*\)\s*\{[^}]*\bsharpenNormal\(/);
  for (const [name, source] of [
    ['shading.vert.glsl', vertex],
    ['tests/fragment.glsl', kernel],
  ]) {
    expect(source, `${name} calls vertexSharpenedNormal`).toMatch(/\bvertexSharpenedNormal\(/);
    expect(source, `${name} unsharp-masks by itself`).not.toMatch(/\bsharpenNormal\(/);
  }
  expect(vertex).toContain('#include "chunks/sharpening.glsl"');
});

test('the Blinn specular lobe is written once, in chunks/specularLobe.glsl, and the lit styles call it', () => {
  const chunkDir = resolve(shaders, 'chunks');
  const halfway = /safeNormalize\(\s*lightDirection\s*\+\s*viewDirection/;
  const writers = readdirSync(chunkDir).filter((name) => halfway.test(code(read(`chunks/${name}`))));
  expect(writers).toEqual(['specularLobe.glsl']);
  for (const style of ['blinnPhong', 'gooch', 'toon']) expect(code(read(`chunks/${style}.glsl`))).toMatch(/\bblinnSpecular\(/);
});

test("the depth-gradient pass has its own fragment stage, taking n' from the same body", () => {
  const pass = code(read('depthGradient.frag.glsl'));
  expect(pass.match(/#include\s+"chunks\/shadeSurface\.glsl"/g)).toHaveLength(1);
  expect(pass).toMatch(/\bsurfaceNormals\(/);
  for (const name of BODY_CALLS)
    expect(pass, `depthGradient.frag.glsl calls ${name}() itself`).not.toMatch(new RegExp(`\\b${name}\\s*\\(`));
  expect(code(read('shading.frag.glsl'))).not.toContain('PASS_DEPTH_GRADIENT');
});

/**
 * Names declared at file scope that are neither uniforms, inputs, outputs nor constants:
 * state one function sets and another reads. Brace blocks (function bodies, structs) and
 * preprocessor lines are dropped first, so only file-scope statements remain.
 */
function fileScopeVariables(source: string): string[] {
  let text = code(source).replace(/^[ \t]*#.*$/gm, '');
  for (let previous = ''; previous !== text;) [previous, text] = [text, text.replace(/\{[^{}]*\}/g, ';')];
  return text
    .split(';')
    .map((statement) => statement.replace(/\s+/g, ' ').trim())
    .filter((statement) => !/^(uniform|in|out|const|layout|precision|struct|flat|smooth|centroid)\b/.test(statement))
    .map((statement) => /^(?:(?:highp|mediump|lowp) )?\w+ (\w+)\s*(?:\[[^\]]*\])?\s*(?:=.*)?$/.exec(statement)?.[1])
    .filter((name): name is string => name !== undefined);
}

test('chunks return their values: no shader keeps state in a file-scope variable', () => {
  // the parser itself: a global is found, a function, uniform, input or struct is not
  expect(
    fileScopeVariables(
      'uniform float a;\nin vec3 b;\nfloat curvatureP;\nstruct S {\n float x;\n};\nvec3 f(vec3 v) {\n float local;\n return v;\n}\nhighp float g = 1.0;',
    ),
  ).toEqual(['curvatureP', 'g']);
  const files = [
    ...readdirSync(shaders).filter((name) => name.endsWith('.glsl')),
    ...readdirSync(resolve(shaders, 'chunks')).map((name) => `chunks/${name}`),
    ...readdirSync(resolve(shaders, 'tests'))
      .filter((name) => name.endsWith('.glsl'))
      .map((name) => `tests/${name}`),
  ];
  expect(files.length).toBeGreaterThan(20);
  for (const file of files) expect(fileScopeVariables(read(file)), `${file} declares file-scope variables`).toEqual([]);
});
