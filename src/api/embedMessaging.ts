/**
 * The embed API: `window.shading` over postMessage, for pages that show the app in an
 * iframe.
 *
 *   host -> app   { type: 'get' | 'set' | 'snapshot', id?: string | number, patch?: {...} }
 *   app -> host   { type: 'result', id, value } | { type: 'error', id?, message }
 *                 { type: 'ready', settings } once the first frame is drawn
 *                 { type: 'error', message } when the app reports a problem
 *                 { type: 'lessonstep', lesson, lessonStep, steps, title } when a lesson's step changes ('' when it is left)
 *
 * Who may talk: the app's own origin, plus the origins listed in `?origins=a,b` (or `*`).
 * Without `origins=`, any origin may read (get, snapshot, the events) but only the app's
 * own origin may `set`. A reader that sends `set` gets an error reply with its id; an
 * origin with no access gets nothing at all. A host whose origin is opaque ("null":
 * sandboxed iframes, data: pages) is answered with target origin '*' when the rules let
 * it read, as its origin cannot be named. Every message is sized (bounded, no
 * serialisation) and checked against the schema below before anything acts on it; a
 * malformed one gets an error reply, never an exception. docs/embedding-security.md.
 */
import type { ShadingApi } from './automationApi.ts';
import { checkMessageBudget } from './messageBudget.ts';
import { describeValue } from '../settings/validateSettings.ts';

export const MAX_MESSAGE_BYTES = 64 * 1024;
const MESSAGE_TYPES = ['get', 'set', 'snapshot'] as const;
type MessageType = (typeof MESSAGE_TYPES)[number];

export interface EmbedAccess {
  /** Origins that may read and write; '*' for all. */
  writers: Set<string>;
  /** Whether origins not in `writers` may read. */
  anyoneMayRead: boolean;
}

export function embedAccessFromQuery(search: string, ownOrigin: string): EmbedAccess {
  const listed = new URLSearchParams(search).get('origins');
  const writers = new Set([ownOrigin]);
  if (listed === null) return { writers, anyoneMayRead: true };
  for (const origin of listed.split(',').map((o) => o.trim())) {
    if (origin === '*' || isOrigin(origin)) writers.add(origin);
    else console.warn(`[shading] origins: ${describeValue(origin)} is not an origin like https://example.org; ignored`);
  }
  return { writers, anyoneMayRead: false };
}

/** Exactly an http(s) origin: scheme, host and port only, spelled as the browser spells it. */
function isOrigin(entry: string): boolean {
  if (!/^https?:\/\//.test(entry)) return false;
  try {
    return new URL(entry).origin === entry;
  } catch {
    return false;
  }
}

type Parsed =
  | { ok: true; type: MessageType; id: string | number | undefined; patch: unknown }
  | { ok: false; id: string | number | undefined; message: string };

/** Schema check of an untrusted message; never throws. */
export function parseEmbedMessage(data: unknown): Parsed {
  const isRecord = typeof data === 'object' && data !== null && !Array.isArray(data) && Object.getPrototypeOf(data) === Object.prototype;
  // the id is read (own property only) before the size check, so even a refusal carries it
  const rawId = isRecord && Object.hasOwn(data, 'id') ? (data as Record<string, unknown>).id : undefined;
  const id = (typeof rawId === 'string' && rawId.length <= 64) || (typeof rawId === 'number' && Number.isFinite(rawId)) ? rawId : undefined;
  const budget = checkMessageBudget(data, MAX_MESSAGE_BYTES);
  if (!budget.ok) return { ok: false, id, message: budget.message };
  if (!isRecord) return { ok: false, id: undefined, message: 'message must be an object' };
  const record = data as Record<string, unknown>;
  if (rawId !== undefined && id === undefined)
    return { ok: false, id: undefined, message: 'id must be a string of at most 64 characters or a finite number' };
  if (!Object.hasOwn(record, 'type') || typeof record.type !== 'string' || !(MESSAGE_TYPES as readonly string[]).includes(record.type)) {
    return { ok: false, id, message: `type must be one of ${MESSAGE_TYPES.join(', ')}` };
  }
  const type = record.type as MessageType;
  const patch = Object.hasOwn(record, 'patch') ? record.patch : undefined;
  if (type === 'set' && (typeof patch !== 'object' || patch === null || Array.isArray(patch))) {
    return { ok: false, id, message: 'set needs a patch object' };
  }
  return { ok: true, type, id, patch };
}

export function installEmbedMessaging(
  api: ShadingApi,
  access: EmbedAccess,
  events: { onError: (listener: (message: string) => void) => void },
): void {
  if (window.parent === window) return; // not embedded
  // 'null' (an opaque origin) is never listed: new URL('null') is not an origin
  const mayWrite = (origin: string) => access.writers.has('*') || (origin !== 'null' && access.writers.has(origin));
  const mayRead = (origin: string) => access.anyoneMayRead || mayWrite(origin);
  const readers = new Set<string>(access.anyoneMayRead ? ['*'] : [...access.writers]);
  const post = (message: object, targetOrigin: string) => {
    try {
      window.parent.postMessage(message, targetOrigin);
    } catch (error) {
      // one bad target must not keep the message from the others
      console.warn(`[shading] could not post to ${describeValue(targetOrigin)}: ${error instanceof Error ? error.message : String(error)}`);
    }
  };
  const broadcast = (message: object) => {
    for (const origin of readers) post(message, origin);
  };

  window.addEventListener('message', (event: MessageEvent) => {
    if (event.source !== window.parent || !mayRead(event.origin)) return;
    // an opaque origin cannot be named as a target: the reply goes to the parent window as '*'
    const reply = (message: object) => post(message, event.origin === 'null' ? '*' : event.origin);
    const parsed = parseEmbedMessage(event.data);
    if (!parsed.ok) {
      reply({ type: 'error', id: parsed.id, message: parsed.message });
      return;
    }
    const { type, id } = parsed;
    const run = async (): Promise<unknown> => {
      switch (type) {
        case 'get':
          return api.get();
        case 'snapshot':
          return api.snapshot();
        case 'set':
          if (!mayWrite(event.origin)) throw new Error(`origin ${event.origin} may read but not set (see the origins= parameter)`);
          await api.set(parsed.patch as Parameters<ShadingApi['set']>[0]);
          return api.get();
      }
    };
    run().then(
      (value) => reply({ type: 'result', id, value }),
      (error: unknown) => reply({ type: 'error', id, message: error instanceof Error ? error.message : String(error) }),
    );
  });

  events.onError((message) => broadcast({ type: 'error', message }));
  // the lesson's step changes (src/lessons/LessonController.ts): the host follows the student
  window.addEventListener('shading:lessonstep', (event) => {
    const { lesson, lessonStep, steps, title } = (event as CustomEvent<Record<string, unknown>>).detail;
    broadcast({ type: 'lessonstep', lesson, lessonStep, steps, title });
  });
  void api.ready().then(() => broadcast({ type: 'ready', settings: api.get() }));
}
