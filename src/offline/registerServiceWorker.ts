/**
 * The page's side of the service worker (issue 26, src/offline/serviceWorker.ts): loaded
 * after the first frame, so it costs the start nothing. Registers `sw.js` beside the page
 * (any subfolder), asks it to look for a new build at once, hourly and when the tab comes
 * back, and says in the page when a build other than this page's took over, or when the
 * host serves no sw.js any more: a reload shows it.
 */
import type { StatusOverlay } from '../ui/StatusOverlay.ts';

const HOURLY = 60 * 60 * 1000;
const NEW_BUILD = 'A new version of this app has been published: reload the page to use it.';

/** The build this page is (stamped into index.html by scripts/vite/serviceWorker.ts). */
const ownBuild = () => document.querySelector<HTMLMetaElement>('meta[name="shading-build"]')?.content ?? null;

function buildOf(worker: ServiceWorker): Promise<string> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = (event) => resolve(String(event.data));
    worker.postMessage('version?', [channel.port2]);
  });
}

/** Waits for an idle moment first: installing fetches the whole app (about 1.6 MB) again. */
export async function registerServiceWorker(status: Pick<StatusOverlay, 'showNotice'>): Promise<void> {
  const own = ownBuild();
  let container: ServiceWorkerContainer | undefined;
  try {
    container = navigator.serviceWorker; // undefined outside a secure context; throws in a sandboxed frame
  } catch {
    return;
  }
  if (!own || !container) return;
  let told = false;
  // the controller is the build in charge: after an update it is the new one (it claims the page)
  const compare = async () => {
    const controller = container.controller;
    if (told || !controller || (await buildOf(controller)) === own) return;
    told = true;
    status.showNotice(NEW_BUILD, true);
  };
  container.addEventListener('controllerchange', () => void compare());
  await new Promise((idle) =>
    window.requestIdleCallback ? window.requestIdleCallback(idle, { timeout: 2000 }) : window.setTimeout(idle, 200),
  );
  let registration: ServiceWorkerRegistration;
  try {
    registration = await container.register('./sw.js', { scope: './' });
  } catch (error) {
    console.warn(
      `[shading] no offline copy: the service worker did not register (${error instanceof Error ? error.message : String(error)})`,
    );
    return;
  }
  // A deploy without sw.js (a build from before the offline copy): the browser would keep
  // its copy of this build for ever, so it steps aside and the next load is the host's.
  const withdrawn = async () => {
    const answer = await fetch('./sw.js', { method: 'HEAD', cache: 'no-store' }).catch(() => null); // offline: null
    if (answer?.status !== 404 && answer?.status !== 410) return;
    await registration.unregister();
    told = true;
    status.showNotice(NEW_BUILD, true);
  };
  // now (the browser's own look at each load does not tell the page), hourly and when shown again
  const lookForUpdate = () => void registration.update().catch(withdrawn);
  lookForUpdate();
  window.setInterval(lookForUpdate, HOURLY);
  document.addEventListener('visibilitychange', () => document.visibilityState === 'visible' && lookForUpdate());
  await compare();
}
