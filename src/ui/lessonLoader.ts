/**
 * Loads the lesson chunk (src/lessons/LessonController.ts and the lesson texts) the first
 * time the settings name a lesson, and hands it every settings change after that.
 */
import type { LessonController, LessonHost } from '../lessons/LessonController.ts';
import { SETTINGS_SCHEMA, type Settings } from '../settings/Settings.ts';

export interface LessonLoader {
  follow(settings: Settings): void;
  /** Resolves once an open lesson has caught up with the settings. */
  settled(): Promise<void>;
}

export function lessonLoader(host: LessonHost, keepFirst: readonly string[], problem: (message: string) => void): LessonLoader {
  let controller: Promise<LessonController> | null = null;
  const load = () =>
    (controller ??= import('../lessons/LessonController.ts').then(
      ({ LessonController }) => new LessonController(host, keepFirst),
      (error: unknown) => {
        controller = null;
        problem(`Could not load the lesson: ${error instanceof Error ? error.message : String(error)}`);
        throw error;
      },
    ));
  return {
    follow(settings) {
      if (settings.lesson !== '' || controller)
        load().then(
          (loaded) => loaded.follow(),
          () => undefined,
        );
    },
    async settled() {
      if (!controller) return;
      const loaded = await controller.catch(() => null);
      await loaded?.settled();
    },
  };
}

/**
 * The settings a lesson link names beside its lesson and step (a permalink of a changed
 * step, or a teacher's variation): the first step shown keeps them over its own.
 */
export function settingsTheLinkNames(search: string): string[] {
  const params = new URLSearchParams(search);
  if (!params.has('lesson')) return [];
  const keys = [...params.keys()].map((key) => (key.startsWith('left.') ? 'left' : key));
  return [...new Set(keys)].filter(
    (key) => key !== 'lesson' && key !== 'lessonStep' && (key === 'left' || Object.hasOwn(SETTINGS_SCHEMA, key)),
  );
}
