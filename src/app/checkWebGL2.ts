/** Says in words why this browser cannot run the app, or null when it can. */
export function checkWebGL2(): string | null {
  const probe = document.createElement('canvas');
  const gl = probe.getContext('webgl2');
  if (!gl)
    return 'This app needs WebGL2, which this browser or device does not provide (or it is turned off). Try a current Chrome, Firefox or Safari, or enable hardware acceleration.';
  const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  if (!highp || highp.precision < 23)
    return "This device's GPU lacks high-precision (highp) floats in fragment shaders, which curvature estimation needs.";
  return null;
}
