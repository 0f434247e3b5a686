/**
 * A second viewer for the methods figure's rows on other built-in models: a canvas of the
 * view's CSS size, out of sight, with a ShadingApp of its own (its own context, Worker and
 * mesh), so the figure never changes the viewer the user sees. Disposed after the figure.
 */
import { ShadingApp } from '../app/ShadingApp.ts';
import type { Settings } from '../settings/Settings.ts';
import type { FigureViewer } from './Exporter.ts';

export async function figureViewer(viewCanvas: HTMLCanvasElement, settings: Settings): Promise<FigureViewer> {
  const canvas = document.createElement('canvas');
  canvas.setAttribute('aria-hidden', 'true');
  // laid out (ShadingApp sizes the drawing buffer from the CSS box) but never seen
  Object.assign(canvas.style, {
    position: 'fixed',
    left: '-100000px',
    top: '0',
    width: `${viewCanvas.clientWidth}px`,
    height: `${viewCanvas.clientHeight}px`,
    pointerEvents: 'none',
  });
  document.body.append(canvas);
  let app: ShadingApp | null = null;
  const dispose = () => {
    app?.dispose();
    canvas.remove();
  };
  try {
    app = new ShadingApp(canvas, settings);
    await app.ready();
  } catch (error) {
    dispose();
    throw error;
  }
  const viewer = app;
  return { captureImage: (scale, patch) => viewer.captureImage(scale, patch), dispose };
}
