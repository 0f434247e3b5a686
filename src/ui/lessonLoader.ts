/**
 * Loads the lesson chunk (src/lessons/LessonController.ts and the lesson texts) the first
 * time the settings name a lesson, and hands it every settings change after that.
 */
import type { LessonController, LessonHost } from '../lessons/LessonController.ts';
import type { Settings } from '../settings/Settings.ts';

export interface LessonLoader {
  follow(settings: Settings): void;
  /** Resolves once an open lesson has caught up with the settings. */
  settled(): Promise<void>;
}

export function lessonLoader(host: LessonHost, keepFirst: boolean, problem: (message: string) => void): LessonLoader {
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

/** Whether a link holds settings beyond its lesson and step (a permalink of a changed step): they are kept. */
export function linkKeepsItsSettings(search: string): boolean {
  const params = new URLSearchParams(search);
  const ownKeys = new Set(['lesson', 'lessonStep', 'v', 'embed', 'origins', 'lessonNav']);
  return params.has('lesson') && [...params.keys()].some((key) => !ownKeys.has(key));
}
