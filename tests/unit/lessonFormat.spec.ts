/**
 * The lesson format (src/lessons/lessonFormat.ts), in Node: the built-in lessons pass it, and
 * malformed teacher lessons are refused with a message naming the step and the field.
 */
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { checkLesson, parseLesson, LESSON_FORMAT, MAX_LESSON_BYTES } from '../../src/lessons/lessonFormat.ts';
import { inlineNotation } from '../../src/lessons/inlineNotation.ts';
import { BUILTIN_LESSON_IDS, MAX_LESSON_STEPS } from '../../src/settings/Settings.ts';
import { settingsFromQuery } from '../../src/settings/urlState.ts';
import { DEFAULT_SETTINGS } from '../../src/settings/presets.ts';

const builtin = (id: string): unknown => JSON.parse(readFileSync(new URL(`../../src/lessons/builtin/${id}.json`, import.meta.url), 'utf8'));
const step = (patch: Record<string, unknown> = {}) => ({ title: 'A step', text: 'One sentence. Another one.', settings: {}, ...patch });
const lesson = (steps: unknown, extra: Record<string, unknown> = {}) => ({
  format: LESSON_FORMAT,
  version: 1,
  title: 'A lesson',
  steps,
  ...extra,
});
const problemsOf = (data: unknown) => checkLesson(data).problems.join('\n');

test('the built-in lessons pass the format, with 2 to 5 sentences a step and enough steps', () => {
  const least: Record<string, number> = { method: 8, curvature: 5, methods: 4 };
  for (const id of BUILTIN_LESSON_IDS) {
    const check = checkLesson(builtin(id));
    expect(check.problems, id).toEqual([]);
    expect(check.lesson!.steps.length, id).toBeGreaterThanOrEqual(least[id]);
    for (const [index, { text }] of check.lesson!.steps.entries()) {
      const sentences = text.split(/(?<=[.!?])\s+(?=[A-Z])/).length;
      expect(sentences, `${id} step ${index + 1}`).toBeGreaterThanOrEqual(2);
      expect(sentences, `${id} step ${index + 1}`).toBeLessThanOrEqual(5);
    }
  }
});

test('a good teacher lesson: camera, controls, probe, equation and link are read', () => {
  const check = checkLesson(
    lesson([
      step({
        settings: { mode: 'mask', sigma: 4 },
        camera: { azimuth: 30, elevation: 10, distance: 2 },
        controls: ['sigma'],
        probe: { x: 0.5, y: 0.25 },
        equation: 'G(δ,P)',
        tryThis: 'Drag sigma.',
        link: { href: 'report.html', label: 'the report' },
      }),
    ]),
  );
  expect(check.problems).toEqual([]);
  const [only] = check.lesson!.steps;
  expect(only.settings).toEqual({ mode: 'mask', sigma: 4, cameraAzimuth: 30, cameraElevation: 10, cameraDistance: 2 });
  expect(only.probe).toEqual({ x: 0.5, y: 0.25 });
  expect(only.link).toEqual({ href: 'report.html', label: 'the report' });
});

const malformed: [string, () => ReturnType<typeof checkLesson>, RegExp][] = [
  ['not JSON', () => parseLesson('{ "format": '), /not JSON/],
  ['an array', () => parseLesson('[1, 2]'), /must be a JSON object/],
  ['a wrong format', () => checkLesson(lesson([step()], { format: 'slides' })), /"format" must be "geometry-shading-lesson"/],
  ['a wrong version', () => checkLesson(lesson([step()], { version: 2 })), /"version" must be 1/],
  ['no steps', () => checkLesson(lesson([])), /"steps" must be a list of at least one step/],
  ['steps not a list', () => checkLesson(lesson({ 0: step() })), /"steps" must be a list/],
  [
    '10,000 steps',
    () => checkLesson(lesson(Array.from({ length: 10_000 }, () => step()))),
    new RegExp(`10000 steps, above the limit of ${MAX_LESSON_STEPS}`),
  ],
  ['a title of the wrong type', () => checkLesson(lesson([step({ title: 42 })])), /step 1 "title" must be a non-empty text, not 42/],
  ['a step that is a string', () => checkLesson(lesson([step(), 'two'])), /step 2: must be an object/],
  [
    'an unknown setting',
    () => checkLesson(lesson([step(), step({ settings: { glow: 1 } })])),
    /step 2 "settings.glow": unknown setting "glow"/,
  ],
  [
    'an out-of-range value',
    () => checkLesson(lesson([step({ settings: { sigma: 99 } })])),
    /step 1 "settings.sigma": 99 is outside \[0, 10\]/,
  ],
  [
    'an unknown mode',
    () => checkLesson(lesson([step({ settings: { mode: 'glossy' } })])),
    /step 1 "settings.mode": "glossy" is not one of/,
  ],
  ['settings of the wrong type', () => checkLesson(lesson([step({ settings: [1] })])), /step 1 "settings": must be an object/],
  ['a step that switches lesson', () => checkLesson(lesson([step({ settings: { lesson: 'method' } })])), /a step cannot set "lesson"/],
  ['markup in text', () => checkLesson(lesson([step({ text: 'Look <b>here</b>.' })])), /step 1 "text" contains markup "<b>"/],
  ['a script tag', () => checkLesson(lesson([step({ tryThis: '<script>alert(1)</script>' })])), /step 1 "tryThis" contains markup/],
  ['an HTML entity', () => checkLesson(lesson([step({ title: 'a &amp; b' })])), /contains markup "&amp;"/],
  [
    'a 10 MB string (file)',
    () => parseLesson(JSON.stringify(lesson([step({ text: 'x'.repeat(10_000_000) })]))),
    new RegExp(`above the limit of ${MAX_LESSON_BYTES}`),
  ],
  [
    'a 10 MB string (data)',
    () => checkLesson(lesson([step({ text: 'x'.repeat(10_000_000) })])),
    /step 1 "text" is 10000000 characters long/,
  ],
  [
    '__proto__ at the top',
    () => parseLesson(`{"format":"${LESSON_FORMAT}","version":1,"title":"t","steps":[],"__proto__":{"x":1}}`),
    /unknown field "__proto__"/,
  ],
  [
    '__proto__ in settings',
    () => parseLesson(JSON.stringify(lesson([step()])).replace('"settings":{}', '"settings":{"__proto__":{"sigma":1}}')),
    /unknown setting "__proto__"/,
  ],
  ['an unknown step field', () => checkLesson(lesson([step({ html: '<p>' })])), /step 1: unknown field "html"/],
  [
    'a control that is no setting',
    () => checkLesson(lesson([step({ controls: ['sigma', 'volume'] })])),
    /step 1 "controls": "volume" is not a setting/,
  ],
  ['a probe outside the view', () => checkLesson(lesson([step({ probe: { x: 2, y: 0 } })])), /step 1 "probe": must be/],
  ['a camera with a typo', () => checkLesson(lesson([step({ camera: { azimut: 10 } })])), /step 1 "camera": unknown field "azimut"/],
  [
    'a javascript: link',
    () => checkLesson(lesson([step({ link: { href: 'javascript:alert(1)', label: 'x' } })])),
    /"link.href".*must be an https:\/\/ address/,
  ],
];

// figures: only an image of this site under lessons/ or an https:// address, with its alt text
const figure = (patch: Record<string, unknown>) =>
  checkLesson(lesson([step({ figure: { src: 'lessons/plot.svg', alt: 'a plot', ...patch } })]));
malformed.push(
  [
    'a figure that is a string',
    () => checkLesson(lesson([step({ figure: 'lessons/plot.svg' })])),
    /step 1 "figure": must be \{ "src", "alt"/,
  ],
  [
    'a figure without alt text',
    () => checkLesson(lesson([step({ figure: { src: 'lessons/plot.svg' } })])),
    /"figure.alt" must be a non-empty text/,
  ],
  ['a figure with empty alt text', () => figure({ alt: '  ' }), /"figure.alt" must be a non-empty text/],
  ['a figure with markup in its alt text', () => figure({ alt: '"><img src=x onerror=alert(1)>' }), /"figure.alt" contains markup/],
  ['a figure with markup in its caption', () => figure({ caption: 'see <a href=x>this</a>' }), /"figure.caption" contains markup/],
  ['a figure with an unknown field', () => figure({ onload: 'alert(1)' }), /"figure": unknown field "onload"/],
  [
    'a javascript: figure',
    () => figure({ src: 'javascript:alert(1)' }),
    /"figure.src": "javascript:alert\(1\)" must be an image of this site/,
  ],
  ['a data: figure', () => figure({ src: 'data:image/png;base64,iVBORw0KGgo=' }), /"figure.src".*must be an image of this site/],
  ['an http:// figure', () => figure({ src: 'http://example.org/plot.svg' }), /"figure.src".*must be an image of this site/],
  ['a protocol-relative figure', () => figure({ src: '//evil.example/plot.svg' }), /"figure.src".*must be an image of this site/],
  ['a figure climbing out of lessons/', () => figure({ src: 'lessons/../index.html' }), /"figure.src".*must be an image of this site/],
  ['a figure outside lessons/', () => figure({ src: 'assets/plot.svg' }), /"figure.src".*must be an image of this site/],
  ['a figure by absolute path', () => figure({ src: '/lessons/plot.svg' }), /"figure.src".*must be an image of this site/],
  ['a figure that is no image', () => figure({ src: 'lessons/example.json' }), /"figure.src".*must be an image of this site/],
  ['a figure with a query', () => figure({ src: 'lessons/plot.svg?x=1' }), /"figure.src".*must be an image of this site/],
  ['an https figure with a password', () => figure({ src: 'https://user:secret@example.org/plot.png' }), /"figure.src".*must be an image/],
  [
    'a figure address of 10,000 characters',
    () => figure({ src: `https://example.org/${'a'.repeat(10_000)}.png` }),
    /"figure.src" is 10024 characters long/,
  ],
);

test('a figure: an image under lessons/ or at an https:// address, with alt text and an optional caption', () => {
  expect(figure({ caption: 'Measured on n_s.' }).lesson!.steps[0].figure).toEqual({
    src: 'lessons/plot.svg',
    alt: 'a plot',
    caption: 'Measured on n_s.',
  });
  expect(figure({ src: 'lessons/2026/error-time.v2.PNG' }).problems).toEqual([]);
  expect(figure({ src: 'https://teacher.example.edu/figures/plot.webp' }).lesson!.steps[0].figure).toMatchObject({ caption: null });
  expect(checkLesson(lesson([step()])).lesson!.steps[0].figure).toBeNull();
  // the built-in curvature lesson's last step shows the measured figure, with the report's link beside it
  const curvature = checkLesson(builtin('curvature')).lesson!;
  const last = curvature.steps[curvature.steps.length - 1];
  expect(last.figure?.src).toBe('lessons/curvature-error-time.svg');
  expect(last.figure?.alt).toMatch(/error against the frame time/);
  expect(last.link?.href).toBe('report.html');
});

for (const [name, run, expected] of malformed) {
  test(`a bad lesson is refused: ${name}`, () => {
    const check = run();
    expect(check.lesson).toBeNull();
    expect(check.problems.join('\n')).toMatch(expected);
  });
}

test('problems are capped, and a refused lesson keeps nothing', () => {
  const many = lesson(Array.from({ length: 50 }, () => step({ settings: { sigma: 'x' } })));
  expect(checkLesson(many).problems).toHaveLength(10);
  expect(problemsOf(many)).toMatch(/^step 1 "settings.sigma"/);
});

test('inline maths: n_s and k^2 become sub- and superscripts, prose underscores stay', () => {
  expect(inlineNotation('n − n_s and (λ|k|)^{alpha}')).toEqual(['n − n', { sub: 's' }, ' and (λ|k|)', { sup: 'alpha' }]);
  expect(inlineNotation('a _ b')).toEqual(['a _ b']);
});

test('lesson and lessonStep are settings of the URL: built-in ids, addresses, steps from 1', () => {
  const warnings: string[] = [];
  const read = (query: string) => settingsFromQuery(query, { ...DEFAULT_SETTINGS }, (message) => warnings.push(message));
  expect(read('?lesson=method&lessonStep=4')).toMatchObject({ lesson: 'method', lessonStep: 4 });
  expect(read('?lesson=https://example.org/lesson.json').lesson).toBe('https://example.org/lesson.json');
  expect(read('?lesson=lessons/example.json').lesson).toBe('lessons/example.json');
  expect(warnings).toEqual([]);
  expect(read('?lesson=javascript:alert(1)').lesson).toBe('');
  expect(read('?lessonStep=0').lessonStep).toBe(1);
  expect(warnings.join('\n')).toMatch(/setting "lesson": "javascript:alert\(1\)" is not one of method, curvature, methods/);
});
