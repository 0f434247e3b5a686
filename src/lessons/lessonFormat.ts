/**
 * The lesson file format (docs/lessons.md) and its check. A lesson is data: a title and
 * steps, each with a text for students and a settings patch checked by the same schema as
 * the URL and set(). Built-in and teacher-authored lessons pass the same check; a bad one
 * is refused whole, with problems that name the step and the field.
 */
import { MAX_LESSON_STEPS, SETTINGS_SCHEMA, SETTING_KEYS, type Settings } from '../settings/Settings.ts';
import { describeValue, parseSettingValue } from '../settings/validateSettings.ts';

export const LESSON_FORMAT = 'geometry-shading-lesson';
export const LESSON_VERSION = 1;
/** A lesson file's largest size: texts only, so far above any real lesson. */
export const MAX_LESSON_BYTES = 1024 * 1024;
const MAX_TITLE = 200;
const MAX_TEXT = 2000;
const MAX_PROBLEMS = 10;

export interface LessonStep {
  title: string;
  text: string;
  /** The step's picture: applied over the defaults, so it is the same whatever came before. */
  settings: Partial<Settings>;
  /** Settings whose controls the panel shows and marks; without any, the panel is hidden. */
  controls: string[];
  /** A term of the equations panel to mark, e.g. "G(δ,P)"; opens the panel. */
  equation: string | null;
  /** Where the pixel probe reads, as fractions of the canvas (0, 0 top left). */
  probe: { x: number; y: number } | null;
  tryThis: string | null;
  link: { href: string; label: string } | null;
  /** An image shown in the card and the handout, e.g. a measured plot: `src` is checked by FIGURE_SOURCE. */
  figure: { src: string; alt: string; caption: string | null } | null;
}

export interface Lesson {
  title: string;
  steps: LessonStep[];
}

export type LessonCheck = { lesson: Lesson; problems: [] } | { lesson: null; problems: string[] };

const LESSON_FIELDS = new Set(['format', 'version', 'title', 'steps']);
const STEP_FIELDS = new Set(['title', 'text', 'settings', 'camera', 'controls', 'equation', 'probe', 'tryThis', 'link', 'figure']);
const FIGURE_FIELDS = new Set(['src', 'alt', 'caption']);
const MAX_ALT = 500;
/**
 * Where a figure may come from: an image of this site under lessons/ (relative, so it works
 * in a subfolder; no "..", no dot files, no query), or an https:// address. Either way it
 * is only ever the src of an <img>, which runs no script (an SVG in an <img> neither runs
 * scripts nor loads anything), and the page's CSP allows images from 'self' and https: only.
 */
const FIGURE_PATH = /^lessons\/([\w-][\w.-]*\/)*[\w-][\w.-]*\.(svg|png|jpe?g|webp)$/i;
const CAMERA_FIELDS: Record<string, keyof Settings> = {
  azimuth: 'cameraAzimuth',
  elevation: 'cameraElevation',
  distance: 'cameraDistance',
};
/** Markup is refused, not escaped: a lesson is plain text, and a tag in it is a mistake to report. */
const MARKUP = /<\s*\/?\s*[a-z!?][^>]*>|&[a-z]+;|&#\d+;/i;

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);

/** Parses and checks a lesson file's text. */
export function parseLesson(text: string): LessonCheck {
  if (text.length > MAX_LESSON_BYTES)
    return { lesson: null, problems: [`the lesson is ${text.length} characters long, above the limit of ${MAX_LESSON_BYTES}`] };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    return { lesson: null, problems: [`the lesson is not JSON (${error instanceof Error ? error.message : String(error)})`] };
  }
  return checkLesson(data);
}

/** Checks parsed lesson data. */
export function checkLesson(data: unknown): LessonCheck {
  const problems: string[] = [];
  const problem = (message: string) => void (problems.length < MAX_PROBLEMS && problems.push(message));
  if (!isRecord(data)) return { lesson: null, problems: ['the lesson must be a JSON object with format, version, title and steps'] };
  for (const key of Object.keys(data)) if (!LESSON_FIELDS.has(key)) problem(`unknown field ${describeValue(key)}`);
  if (data.format !== LESSON_FORMAT) problem(`"format" must be "${LESSON_FORMAT}", not ${describeValue(data.format)}`);
  if (data.version !== LESSON_VERSION) problem(`"version" must be ${LESSON_VERSION}, not ${describeValue(data.version)}`);
  const title = text(data.title, '"title"', MAX_TITLE, problem);
  const steps: LessonStep[] = [];
  if (!Array.isArray(data.steps) || data.steps.length === 0) problem('"steps" must be a list of at least one step');
  else if (data.steps.length > MAX_LESSON_STEPS) problem(`"steps" has ${data.steps.length} steps, above the limit of ${MAX_LESSON_STEPS}`);
  else data.steps.forEach((raw, index) => steps.push(checkStep(raw, `step ${index + 1}`, problem)));
  if (problems.length > 0 || title === null) return { lesson: null, problems };
  return { lesson: { title, steps }, problems: [] };
}

function checkStep(raw: unknown, where: string, problem: (message: string) => void): LessonStep {
  const step: LessonStep = {
    title: '',
    text: '',
    settings: {},
    controls: [],
    equation: null,
    probe: null,
    tryThis: null,
    link: null,
    figure: null,
  };
  if (!isRecord(raw)) {
    problem(`${where}: must be an object with a title, a text and settings`);
    return step;
  }
  for (const key of Object.keys(raw)) if (!STEP_FIELDS.has(key)) problem(`${where}: unknown field ${describeValue(key)}`);
  step.title = text(raw.title, `${where} "title"`, MAX_TITLE, problem) ?? '';
  step.text = text(raw.text, `${where} "text"`, MAX_TEXT, problem) ?? '';
  if (raw.tryThis !== undefined) step.tryThis = text(raw.tryThis, `${where} "tryThis"`, MAX_TEXT, problem);
  if (raw.equation !== undefined) step.equation = text(raw.equation, `${where} "equation"`, 40, problem);
  step.settings = checkSettings(raw.settings, raw.camera, where, problem);
  if (raw.controls !== undefined) {
    if (!Array.isArray(raw.controls) || raw.controls.some((key) => typeof key !== 'string'))
      problem(`${where} "controls": must be a list of setting names`);
    else {
      for (const key of raw.controls as string[])
        if (!(SETTING_KEYS as readonly string[]).includes(key)) problem(`${where} "controls": ${describeValue(key)} is not a setting`);
      step.controls = raw.controls as string[];
    }
  }
  if (raw.probe !== undefined) {
    const { x, y } = isRecord(raw.probe) ? raw.probe : { x: undefined, y: undefined };
    const fraction = (v: unknown) => typeof v === 'number' && v >= 0 && v <= 1;
    if (fraction(x) && fraction(y)) step.probe = { x: x as number, y: y as number };
    else problem(`${where} "probe": must be { "x": 0..1, "y": 0..1 }, fractions of the view from its top left`);
  }
  if (raw.link !== undefined) {
    const link = isRecord(raw.link) ? raw.link : {};
    const href = text(link.href, `${where} "link.href"`, 2048, problem);
    const label = text(link.label, `${where} "link.label"`, MAX_TITLE, problem);
    if (href !== null && !/^(https:\/\/|[\w.-]+(\/[\w.-]+)*(#[\w-]+)?$)/.test(href))
      problem(`${where} "link.href": ${describeValue(href)} must be an https:// address or a path of this site`);
    else if (href !== null && label !== null) step.link = { href, label };
  }
  if (raw.figure !== undefined) step.figure = checkFigure(raw.figure, where, problem);
  return step;
}

function checkFigure(raw: unknown, where: string, problem: (message: string) => void): LessonStep['figure'] {
  if (!isRecord(raw)) {
    problem(`${where} "figure": must be { "src", "alt", "caption" }, an image with its alt text`);
    return null;
  }
  for (const key of Object.keys(raw))
    if (!FIGURE_FIELDS.has(key)) problem(`${where} "figure": unknown field ${describeValue(key)} (src, alt, caption)`);
  const src = text(raw.src, `${where} "figure.src"`, 2048, problem);
  const alt = text(raw.alt, `${where} "figure.alt"`, MAX_ALT, problem);
  const caption = raw.caption === undefined ? null : text(raw.caption, `${where} "figure.caption"`, MAX_TEXT, problem);
  if (src !== null && !FIGURE_PATH.test(src) && !isHttpsImage(src))
    problem(
      `${where} "figure.src": ${describeValue(src)} must be an image of this site under lessons/ (e.g. "lessons/plot.svg"; .svg, .png, .jpg or .webp) or an https:// address`,
    );
  else if (src !== null && alt !== null && (raw.caption === undefined || caption !== null)) return { src, alt, caption };
  return null;
}

/** An https:// address without a user name or password (which would be sent to that host). */
function isHttpsImage(src: string): boolean {
  if (!/^https:\/\/[^\s/?#]/i.test(src) || /\s/.test(src)) return false;
  try {
    const url = new URL(src);
    return url.protocol === 'https:' && url.username === '' && url.password === '';
  } catch {
    return false;
  }
}

function checkSettings(raw: unknown, camera: unknown, where: string, problem: (message: string) => void): Partial<Settings> {
  const patch: Record<string, unknown> = {};
  const one = (key: string, value: unknown, field: string) => {
    if (key === 'lesson' || key === 'lessonStep' || key === 'left') {
      problem(`${where} "${field}": a step cannot set ${describeValue(key)}`);
      return;
    }
    const parsed = parseSettingValue(key, value, (message) =>
      problem(`${where} "${field}": ${message.replace(/^setting "[^"]*": /, '').replace(/;? (ignored|clamped to .*)$/, '')}`),
    );
    if (parsed !== undefined && Object.hasOwn(patch, key) === false) patch[key] = parsed;
  };
  if (!isRecord(raw))
    problem(`${where} "settings": must be an object of settings (as in the URL), e.g. { "mode": "${SETTINGS_SCHEMA.mode.default}" }`);
  else for (const [key, value] of Object.entries(raw)) one(key, value, `settings.${key}`);
  if (camera !== undefined) {
    if (!isRecord(camera)) problem(`${where} "camera": must be { "azimuth", "elevation", "distance" }`);
    else
      for (const [key, value] of Object.entries(camera)) {
        if (Object.hasOwn(CAMERA_FIELDS, key)) one(CAMERA_FIELDS[key], value, `camera.${key}`);
        else problem(`${where} "camera": unknown field ${describeValue(key)} (azimuth, elevation, distance)`);
      }
  }
  return patch as Partial<Settings>;
}

/** A plain-text field: a non-empty string, within its length, without markup. */
function text(raw: unknown, field: string, max: number, problem: (message: string) => void): string | null {
  if (typeof raw !== 'string' || raw.trim() === '') {
    problem(`${field} must be a non-empty text, not ${describeValue(raw)}`);
    return null;
  }
  if (raw.length > max) {
    problem(`${field} is ${raw.length} characters long, above the limit of ${max}`);
    return null;
  }
  const markup = MARKUP.exec(raw);
  if (markup) {
    problem(`${field} contains markup ${describeValue(markup[0])}: lessons are plain text (n_s and k^2 for sub- and superscripts)`);
    return null;
  }
  return raw;
}
