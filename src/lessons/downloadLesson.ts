/**
 * A teacher's lesson file from an address, downloaded like a model (loaders/ModelLoader.ts):
 * http(s) or a path of this site, at most MAX_LESSON_BYTES, with progress, kept in a cache
 * of its own so that a lecture survives a flaky network.
 */
import { MAX_LESSON_BYTES } from './lessonFormat.ts';
import { formatBytes } from '../loaders/limits.ts';

const CACHE_NAME = 'geometry-shading-lessons-v1';

export class LessonDownloadProblem extends Error {}

export async function downloadLesson(address: string, progress: (label: string, fraction: number) => void): Promise<string> {
  let url: URL;
  try {
    url = new URL(address, window.location.href);
  } catch {
    throw new LessonDownloadProblem(`${address} is not an address`);
  }
  if (url.protocol !== 'https:' && url.protocol !== 'http:')
    throw new LessonDownloadProblem(`only http:// and https:// lessons can be loaded, not ${url.protocol}`);
  const cache = typeof caches === 'undefined' ? null : await caches.open(CACHE_NAME).catch(() => null);
  let response: Response;
  try {
    // the network first (a teacher's edit shows at once), the cache when it fails
    response = await fetch(url.href, { mode: 'cors', credentials: 'omit', cache: 'no-cache' });
  } catch (error) {
    const cached = await cache?.match(url.href).catch(() => undefined);
    if (cached) return cached.text();
    throw new LessonDownloadProblem(
      `the download from ${url.host} failed: the server did not answer, or does not let this page read the file (no CORS header) (${error instanceof Error ? error.message : String(error)})`,
    );
  }
  if (!response.ok) throw new LessonDownloadProblem(`the server answered ${response.status} for ${url.href}`);
  const declared = Number(response.headers.get('content-length'));
  if (declared > MAX_LESSON_BYTES)
    throw new LessonDownloadProblem(`the lesson is ${formatBytes(declared)}, above the limit of ${formatBytes(MAX_LESSON_BYTES)}`);
  const reader = response.body?.getReader();
  if (!reader) return response.text();
  const chunks: Uint8Array[] = [];
  let received = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    received += value.length;
    if (received > MAX_LESSON_BYTES) {
      await reader.cancel();
      throw new LessonDownloadProblem(`the lesson is above the limit of ${formatBytes(MAX_LESSON_BYTES)}`);
    }
    chunks.push(value);
    progress(`Downloading the lesson: ${formatBytes(received)}`, declared > 0 ? Math.min(1, received / declared) : 0);
  }
  const text = new TextDecoder().decode(await new Blob(chunks as BlobPart[]).arrayBuffer());
  await cache?.put(url.href, new Response(text, { headers: { 'content-type': 'application/json' } })).catch(() => undefined);
  return text;
}
