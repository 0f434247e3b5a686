/**
 * The service worker (issue 26): the app works offline after the first visit.
 * scripts/vite/serviceWorker.ts builds this file into `sw.js` beside index.html, with the
 * build's files (PRECACHE, paths relative to sw.js) and its version (VERSION) put in front.
 *
 * - Install: this build's files go into a cache of their own, fetched past the HTTP cache;
 *   then it takes over at once (skipWaiting, claim), so that a reload always gets it.
 * - The page (index.html with any query: permalinks, embeds) and its files come from that
 *   cache; an older build's hashed files too, for a page that still runs it.
 * - Everything else (other origins, `?model=<url>` downloads, the other pages) is not
 *   touched: it goes to the network as without a service worker.
 */
declare const PRECACHE: readonly string[];
declare const VERSION: string;

const worker = self as unknown as ServiceWorkerGlobalScope;
const PREFIX = 'shading-app-';
const CURRENT = `${PREFIX}${VERSION}`;
const folder = new URL('./', worker.location.href);
const pageUrl = new URL('index.html', folder).href;
const assetsUrl = new URL('assets/', folder).href;
const precached = new Set(PRECACHE.map((path) => new URL(path, folder).href));

/** A response as fetched, without its redirect flag: a navigation may not be answered with a redirected one. */
async function fetchFresh(url: string): Promise<Response> {
  const response = await fetch(new Request(url, { cache: 'reload', credentials: 'same-origin' }));
  if (!response.ok) throw new Error(`${url}: ${response.status}`);
  return response.redirected ? new Response(await response.blob(), { headers: response.headers }) : response;
}

worker.addEventListener('install', (event) => {
  event.waitUntil(
    (async () => {
      await caches.delete(CURRENT); // a build deployed again: its cache anew, last in caches.keys()' order
      const cache = await caches.open(CURRENT);
      try {
        await Promise.all([...precached].map(async (url) => cache.put(url, await fetchFresh(url))));
      } catch (error) {
        await caches.delete(CURRENT); // no half-filled cache left to be taken for a build
        throw error;
      }
      await worker.skipWaiting();
    })(),
  );
});

worker.addEventListener('activate', (event) => {
  event.waitUntil(
    (async () => {
      // keep the build this one replaces (a page still open on it loads its lazy files from it)
      const older = (await caches.keys()).filter((name) => name.startsWith(PREFIX) && name !== CURRENT);
      await Promise.all(older.slice(0, -1).map((name) => caches.delete(name)));
      await worker.clients.claim();
    })(),
  );
});

/** This build's copy, else an older build's, else the network. */
async function fromCaches(key: string, request: Request): Promise<Response> {
  const names = (await caches.keys()).filter((name) => name.startsWith(PREFIX) && name !== CURRENT).reverse();
  for (const name of [CURRENT, ...names]) {
    const hit = await (await caches.open(name)).match(key);
    if (hit) return hit;
  }
  return fetch(request);
}

worker.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET') return;
  const url = new URL(request.url);
  url.hash = '';
  const path = `${url.origin}${url.pathname}`;
  if (request.mode === 'navigate' && (path === folder.href || path === pageUrl)) event.respondWith(fromCaches(pageUrl, request));
  else if (url.search === '' && (precached.has(path) || path.startsWith(assetsUrl))) event.respondWith(fromCaches(path, request));
});

// the page asks which build is in charge (src/offline/registerServiceWorker.ts)
worker.addEventListener('message', (event) => {
  if (event.data === 'version?') event.ports[0]?.postMessage(VERSION);
});

export {}; // a module to the type checker; the build drops this line (sw.js is a classic script)
