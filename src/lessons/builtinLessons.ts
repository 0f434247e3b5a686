/** The built-in lessons: JSON data in builtin/, each a chunk of its own loaded when opened. */
import type { BUILTIN_LESSON_IDS } from '../settings/Settings.ts';

type BuiltinId = (typeof BUILTIN_LESSON_IDS)[number];

export const BUILTIN_LESSONS: Record<BuiltinId, () => Promise<unknown>> = {
  method: () => import('./builtin/method.json').then((module) => module.default),
  curvature: () => import('./builtin/curvature.json').then((module) => module.default),
  methods: () => import('./builtin/methods.json').then((module) => module.default),
};

export function isBuiltinLesson(id: string): id is BuiltinId {
  return Object.hasOwn(BUILTIN_LESSONS, id);
}
