/**
 * Whether this browser can run the app. The viewer checks the very context it then draws
 * with (openViewerContext): a second, probing context cost 40-370 ms of the cold start-up on
 * SwiftShader, the first context creation of a page being the slow one (issue 14).
 */

/** What three.js's WebGLRenderer asks for with the viewer's options (antialias, high-performance); the rest are WebGL's defaults, as three's. */
const VIEWER_CONTEXT_ATTRIBUTES: WebGLContextAttributes = { antialias: true, powerPreference: 'high-performance' };

/** Says in words why this context cannot run the app (null: none), or null when it can. */
export function webGL2Problem(gl: WebGL2RenderingContext | null): string | null {
  if (!gl)
    return 'This app needs WebGL2, which this browser or device does not provide (or it is turned off). Try a current Chrome, Firefox or Safari, or enable hardware acceleration.';
  const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  if (!highp || highp.precision < 23)
    return "This device's GPU lacks high-precision (highp) floats in fragment shaders, which curvature estimation needs.";
  return null;
}

/** The viewer's WebGL2 context on `canvas`, or in words why there is none it can use (that context is then let go). */
export function openViewerContext(canvas: HTMLCanvasElement): { context: WebGL2RenderingContext } | { problem: string } {
  const gl = canvas.getContext('webgl2', VIEWER_CONTEXT_ATTRIBUTES);
  const problem = webGL2Problem(gl);
  if (problem === null) return { context: gl! };
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return { problem };
}

/** The same check on a probe context of its own, for pages that make their contexts later (the report). */
export function checkWebGL2(): string | null {
  const gl = document.createElement('canvas').getContext('webgl2');
  const problem = webGL2Problem(gl);
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return problem;
}
