/**
 * Per-frame cost: the median over N frames, from a GPU timer query where the context has
 * EXT_disjoint_timer_query_webgl2, else a wall clock around the draw and a 1-pixel
 * readPixels that waits for the GPU (gl.finish returns at once on some drivers).
 */
export type TimingMethod = 'gpu-timer-query' | 'readpixels-wall-clock';

export interface FrameTiming {
  medianMilliseconds: number;
  frames: number;
  method: TimingMethod;
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

export async function timeFrames(gl: WebGL2RenderingContext, draw: () => void, frames = 20): Promise<FrameTiming> {
  const timer = gl.getExtension('EXT_disjoint_timer_query_webgl2') as { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } | null;
  const pixel = new Uint8Array(4);
  draw(); // warm-up: program compilation and uploads are not frame cost
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  if (timer) {
    const samples: number[] = [];
    for (let attempt = 0; samples.length < frames && attempt < frames * 3; attempt++) {
      const query = gl.createQuery()!;
      gl.beginQuery(timer.TIME_ELAPSED_EXT, query);
      draw();
      gl.endQuery(timer.TIME_ELAPSED_EXT);
      while (!gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) await nextFrame();
      if (!gl.getParameter(timer.GPU_DISJOINT_EXT)) samples.push(gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6);
      gl.deleteQuery(query);
    }
    if (samples.length >= frames) return { medianMilliseconds: median(samples), frames: samples.length, method: 'gpu-timer-query' };
  }
  const samples: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    draw();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    samples.push(performance.now() - start);
  }
  return { medianMilliseconds: median(samples), frames, method: 'readpixels-wall-clock' };
}
