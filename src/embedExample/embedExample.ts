/**
 * embed-example.html: a host page that embeds the viewer and drives it with postMessage.
 * `?app=<url>` points it at another copy of the app (http or https only).
 */
const frame = document.getElementById('figure') as HTMLIFrameElement;
const log = document.getElementById('log') as HTMLPreElement;
const picture = document.getElementById('picture') as HTMLImageElement;

function appUrl(): URL {
  const requested = new URLSearchParams(location.search).get('app');
  const url = new URL(requested ?? './index.html', location.href);
  if (url.protocol !== 'http:' && url.protocol !== 'https:') throw new Error('app must be an http(s) URL');
  url.searchParams.set('embed', '1');
  // allow this page to set values, not only read them (?trust=0 leaves the app's own origins=)
  if (new URLSearchParams(location.search).get('trust') !== '0') url.searchParams.set('origins', location.origin);
  // ?lessonNav=1: this page drives the lesson, the embed hides its own lesson buttons
  if (new URLSearchParams(location.search).get('lessonNav') === '1') url.searchParams.set('lessonNav', '0');
  return url;
}

const app = appUrl();
frame.src = app.href;

type Reply = { type: string; id?: string | number; value?: unknown; message?: string; settings?: unknown };
const pending = new Map<string | number, (reply: Reply) => void>();
const events: Reply[] = [];
let nextId = 1;

window.addEventListener('message', (event: MessageEvent<Reply>) => {
  if (event.origin !== app.origin || event.source !== frame.contentWindow) return;
  const reply = event.data;
  log.textContent += `${JSON.stringify(reply).slice(0, 160)}\n`;
  if (reply.type === 'lessonstep') showLessonStep(reply as unknown as LessonStep);
  if (reply.id !== undefined && pending.has(reply.id)) {
    pending.get(reply.id)!(reply);
    pending.delete(reply.id);
  } else {
    events.push(reply);
  }
});

function send(message: Record<string, unknown>): Promise<Reply> {
  const id = nextId++;
  return new Promise((resolve) => {
    pending.set(id, resolve);
    frame.contentWindow!.postMessage({ ...message, id }, app.origin);
  });
}

for (const button of document.querySelectorAll<HTMLButtonElement>('button[data-mode]')) {
  button.addEventListener('click', () => void send({ type: 'set', patch: { mode: button.dataset.mode } }));
}
// the lesson as the student moves through it (the app's lessonstep events)
type LessonStep = { lesson: string; lessonStep: number; steps: number; title: string };
const stepShown = document.getElementById('lesson-step') as HTMLOutputElement;
let lessonStep = 0;
function showLessonStep(step: LessonStep): void {
  lessonStep = step.lesson === '' ? 0 : step.lessonStep;
  stepShown.textContent = step.lesson === '' ? 'no lesson' : `${step.lessonStep} / ${step.steps}: ${step.title}`;
}
for (const button of document.querySelectorAll<HTMLButtonElement>('button[data-lesson-step]')) {
  button.addEventListener('click', () => {
    const next = Math.max(1, lessonStep + Number(button.dataset.lessonStep));
    void send({ type: 'set', patch: { lesson: 'method', lessonStep: next } });
  });
}
document.getElementById('snapshot')!.addEventListener('click', () => void showSnapshot());
async function showSnapshot(): Promise<void> {
  const reply = await send({ type: 'snapshot' });
  if (typeof reply.value === 'string' && reply.value.startsWith('data:image/png')) picture.src = reply.value;
}

/** For tests: send raw messages and see the events. */
(window as unknown as { embedHost: object }).embedHost = {
  send,
  /** posts without an id and resolves with the next unsolicited message, or null after `ms` */
  postRaw(message: unknown, ms = 2000): Promise<Reply | null> {
    const before = events.length;
    frame.contentWindow!.postMessage(message, app.origin);
    return new Promise((resolve) => {
      const started = performance.now();
      const poll = () => {
        if (events.length > before) resolve(events[before]);
        else if (performance.now() - started > ms) resolve(null);
        else setTimeout(poll, 25);
      };
      poll();
    });
  },
  events,
};
