/**
 * An embed gives its WebGL context back while it is out of view, so a page of many
 * embeds stays under the browser's cap on live contexts (Chromium keeps 16 and drops the
 * oldest). The margin keeps a context alive just before and after it is seen.
 */
import type { ShadingApp } from './ShadingApp.ts';

export function releaseContextOutOfView(app: ShadingApp, canvas: HTMLCanvasElement, margin = '100px'): () => void {
  if (typeof IntersectionObserver === 'undefined') return () => undefined;
  const observer = new IntersectionObserver(
    (entries) => {
      const latest = entries[entries.length - 1];
      app.setOnScreen(latest.isIntersecting);
    },
    { rootMargin: margin },
  );
  observer.observe(canvas);
  return () => observer.disconnect();
}
