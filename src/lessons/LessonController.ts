/**
 * A lesson in the page: follows the `lesson` and `lessonStep` settings (URL, set(), keys,
 * buttons, the back button), loads the lesson, and opens a step by applying exactly its
 * settings over the defaults, so its picture is the same whatever came before. A lazy
 * chunk of its own (ui/lessonLoader.ts): a page without a lesson never loads it.
 *
 * Keys while a lesson is open: PageDown / PageUp (what presentation clickers send), Home,
 * End and Escape anywhere but in a text field; Right / Left too, except on the focused view,
 * where the arrows orbit (ui/viewKeys.ts stops them there).
 */
import type { ShadingApp } from '../app/ShadingApp.ts';
import type { Settings } from '../settings/Settings.ts';
import { DEFAULT_SETTINGS } from '../settings/presets.ts';
import { applyPatch } from '../settings/validateSettings.ts';
import type { StatusOverlay } from '../ui/StatusOverlay.ts';
import type { ControlPanel } from '../ui/ControlPanel.ts';
import type { EquationsPanel } from '../ui/EquationsPanel.ts';
import { NARROW_SCREEN } from '../ui/narrowScreen.ts';
import { BUILTIN_LESSONS, isBuiltinLesson } from './builtinLessons.ts';
import { checkLesson, parseLesson, type Lesson, type LessonStep } from './lessonFormat.ts';
import { downloadLesson } from './downloadLesson.ts';
import { LessonPanel } from './LessonPanel.ts';
import { buildHandout } from './lessonHandout.ts';

/** The page event a step change dispatches on window (the embed forwards it as `lessonstep`). */
export const LESSON_STEP_EVENT = 'shading:lessonstep';

export interface LessonStepDetail {
  lesson: string;
  lessonStep: number;
  steps: number;
  title: string;
}

export interface LessonHost {
  app: ShadingApp;
  root: HTMLElement;
  stack: HTMLElement;
  canvas: HTMLCanvasElement;
  status: StatusOverlay;
  equations: EquationsPanel;
  /** The control panel, or null where the page has none open (an embed). */
  panel(): Promise<ControlPanel | null>;
  probe: { at(x: number, y: number): void; hide(): void };
  /** false: the host page drives the lesson (`lessonNav=0`): no buttons, no keys. */
  navigation: boolean;
}

export class LessonController {
  private lesson: { address: string; data: Lesson } | null = null;
  private panel: LessonPanel | null = null;
  private shownStep = 0;
  private work: Promise<void> = Promise.resolve();
  private handoutPage: HTMLElement | null = null;
  /** `?handout=1`: the handout of the first lesson opened. */
  private handoutAsked = new URLSearchParams(window.location.search).get('handout') === '1';

  /** keepFirst: the settings the page's link names beside the step (ui/lessonLoader.ts): the first step shown keeps them. */
  constructor(
    private readonly host: LessonHost,
    private keepFirst: readonly string[],
  ) {
    window.addEventListener('keydown', (event) => this.key(event));
  }

  /** Resolves once the lesson has caught up with the settings and drawn the step. */
  settled(): Promise<void> {
    return this.work;
  }

  /** The settings changed: catch up with their lesson and step (queued, so steps never interleave). */
  follow(): void {
    this.work = this.work
      .then(() => this.sync())
      .catch((error: unknown) => this.problem(error instanceof Error ? error.message : String(error)));
  }

  private async sync(): Promise<void> {
    const { app } = this.host;
    const { lesson: address, lessonStep } = app.get();
    if (address === '') {
      if (this.panel) this.leave();
      return;
    }
    if (this.lesson?.address !== address) {
      const data = await this.load(address);
      if (app.get().lesson !== address) return; // another lesson was asked for meanwhile: the next sync opens it
      if (!data) {
        // a bad lesson changes nothing: the settings go back to the lesson shown before (or none)
        await app.set({ lesson: this.lesson?.address ?? '', lessonStep: this.shownStep || 1 });
        return;
      }
      this.panel?.remove();
      this.lesson = { address, data };
      this.shownStep = 0;
      const actions = { go: (step: number) => this.go(step), close: () => this.leave(), handout: () => this.handout() };
      this.panel = new LessonPanel(this.host.stack, data, actions, this.host.navigation);
      this.host.root.classList.add('lesson-open');
      this.panel.element.focus({ preventScroll: true });
    }
    const count = this.lesson.data.steps.length;
    let step = lessonStep;
    if (step > count) {
      this.problem(`lesson ${address}: step ${step} does not exist (the lesson has ${count} steps); showing step ${count}`);
      step = count;
    }
    if (step !== this.shownStep || app.get().lessonStep !== step) await this.open(step);
    if (this.handoutAsked) {
      this.handoutAsked = false;
      this.handout();
    }
  }

  /** The handout: each step drawn from its own settings (the lesson keys kept, so no step opens), then the shown step again. */
  private handout(): void {
    this.work = this.work.then(async () => {
      const { app, root } = this.host;
      if (!this.lesson || this.handoutPage) return;
      const { address, data } = this.lesson;
      const keys = { lesson: address, lessonStep: this.shownStep };
      const settingsOf = (step: number) => applyPatch(applyPatch({ ...DEFAULT_SETTINGS }, data.steps[step - 1].settings), keys);
      const shown = app.get();
      const page = await buildHandout(
        data,
        async (step) => {
          await app.set(settingsOf(step));
          return app.snapshot();
        },
        () => {
          page.remove();
          this.handoutPage = null;
        },
      );
      await app.set(shown);
      this.handoutPage = page;
      root.append(page);
    });
  }

  private async load(address: string): Promise<Lesson | null> {
    const { status } = this.host;
    const startedAt = performance.now();
    let check;
    try {
      if (isBuiltinLesson(address)) check = checkLesson(await BUILTIN_LESSONS[address]());
      else
        check = parseLesson(
          await downloadLesson(address, (label, fraction) => status.setProgress(label, fraction)).finally(() =>
            status.setProgress('', null),
          ),
        );
    } catch (error) {
      this.problem(`Could not open the lesson ${address}: ${error instanceof Error ? error.message : String(error)}`);
      return null;
    }
    if (!check.lesson) {
      this.problem(`The lesson ${address} was not opened: ${check.problems.join('; ')}`);
      return null;
    }
    status.resolved('lesson', startedAt);
    return check.lesson;
  }

  /** Opens a step: exactly its settings over the defaults (the first one shown: and the settings its link names). */
  private async open(step: number): Promise<void> {
    const { app } = this.host;
    const lesson = this.lesson!;
    const shown = lesson.data.steps[step - 1];
    this.shownStep = step; // before set(): the change it announces is this one
    this.panel?.show(step);
    const current = app.get() as unknown as Record<string, unknown>;
    const linked = Object.fromEntries(this.keepFirst.map((key) => [key, current[key]])) as Partial<Settings>;
    this.keepFirst = [];
    const stepSettings = applyPatch(applyPatch({ ...DEFAULT_SETTINGS }, shown.settings), linked);
    const settings: Settings = applyPatch(stepSettings, { lesson: lesson.address, lessonStep: step });
    await app.set(settings);
    await this.decorate(shown);
    this.announce();
  }

  /** What a step shows beside the picture: its controls (else no panel), its equation, its probe. */
  private async decorate(step: LessonStep): Promise<void> {
    const { root, equations, canvas, probe } = this.host;
    const controls = step.controls.length > 0;
    root.classList.toggle('lesson-controls', controls);
    const panel = await this.host.panel();
    if (panel) {
      panel.gui.show(controls);
      // on a phone it stays folded to its title bar: opened, it would cover the step's text
      if (controls && !window.matchMedia(NARROW_SCREEN).matches) panel.gui.open();
      panel.highlight(step.controls);
    }
    if (step.equation !== null && !equations.open) equations.toggle();
    else if (step.equation === null) equations.close();
    equations.highlight(step.equation); // once open, so that its line can scroll into view
    if (step.probe) probe.at(step.probe.x * canvas.clientWidth, step.probe.y * canvas.clientHeight);
    else probe.hide();
  }

  private go(step: number): void {
    if (!this.lesson) return;
    const clamped = Math.min(this.lesson.data.steps.length, Math.max(1, step));
    if (clamped === this.shownStep) return;
    void this.host.app.set({ lessonStep: clamped });
  }

  /** Esc or ×: the lesson goes, the picture and its settings stay. */
  private leave(): void {
    const { app, root, equations } = this.host;
    this.panel?.remove();
    this.handoutPage?.remove();
    this.handoutPage = null;
    this.panel = null;
    this.lesson = null;
    this.shownStep = 0;
    root.classList.remove('lesson-open', 'lesson-controls');
    equations.highlight(null);
    void this.host.panel().then((panel) => {
      panel?.gui.show(true);
      panel?.highlight([]);
    });
    if (app.get().lesson !== '') void app.set({ lesson: '', lessonStep: 1 });
    this.announce();
  }

  private key(event: KeyboardEvent): void {
    if (!this.lesson || !this.host.navigation || event.ctrlKey || event.metaKey || event.altKey) return;
    const target = event.target as HTMLElement | null;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
    const last = this.lesson.data.steps.length;
    const steps: Record<string, number> = {
      ArrowRight: this.shownStep + 1,
      PageDown: this.shownStep + 1,
      ArrowLeft: this.shownStep - 1,
      PageUp: this.shownStep - 1,
      Home: 1,
      End: last,
    };
    if (event.key === 'Escape') this.leave();
    else if (Object.hasOwn(steps, event.key)) {
      event.preventDefault();
      this.go(steps[event.key]);
    }
  }

  private announce(): void {
    const detail: LessonStepDetail = this.lesson
      ? {
          lesson: this.lesson.address,
          lessonStep: this.shownStep,
          steps: this.lesson.data.steps.length,
          title: this.lesson.data.steps[this.shownStep - 1].title,
        }
      : { lesson: '', lessonStep: 0, steps: 0, title: '' };
    window.dispatchEvent(new CustomEvent(LESSON_STEP_EVENT, { detail }));
  }

  private problem(message: string): void {
    console.warn(`[shading] ${message}`);
    this.host.status.showError(message, 'lesson');
  }
}
