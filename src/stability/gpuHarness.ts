/**
 * GPU harness for the shader chunks: compiles a test kernel from shaders/tests/ (which
 * #includes the real chunks from shaders/chunks/), feeds it up to four vec4 inputs per
 * sample from an RGBA32F texture, runs it once per sample in a fragment shader drawing
 * into an RGBA32F framebuffer (EXT_color_buffer_float) and reads the floats back. NaN and
 * Inf survive the whole trip, which an 8-bit canvas would hide.
 *
 * Layout: sample i is pixel (i % width, floor(i / width)); its k-th input vec4 is texel
 * (4 (i % width) + k, floor(i / width)). A kernel sees them as in0..in3 and returns one
 * vec4. Samples that share a 2x2 pixel quad share derivatives (dFdx, dFdy), so kernels
 * that need derivatives (curvature) are fed with width 2 and one quad per 4 samples.
 */
import { resolveIncludes } from '../render/shaderSource.ts';
import '../render/allShaderChunks.ts';

const kernelFiles = import.meta.glob('../../shaders/tests/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<
  string,
  string
>;

/** Kernel sources by name (file name without .glsl). */
export const KERNELS = new Map<string, string>(
  Object.entries(kernelFiles).map(([path, source]) => [path.replace(/^.*\//, '').replace(/\.glsl$/, ''), source]),
);

export type UniformValue = number | boolean | readonly number[];

export interface KernelRequest {
  kernel: string;
  /** Up to four arrays, each 4 floats per sample (vec4 in0..in3). Missing ones read as 0. */
  inputs: ReadonlyArray<ArrayLike<number>>;
  /** Samples per row (default min(count, 1024)). Use 2 for derivative quads. */
  width?: number;
  /** Uniform values by name; vectors as arrays. Unset uniforms keep GL's default 0. */
  uniforms?: Record<string, UniformValue>;
  /** Names to #define before the kernel (e.g. USE_REFLECTANCE_SCALING, a style's STYLE_<STYLE>). */
  defines?: readonly string[];
  /** Default float precision of the kernel: highp (as the app) or mediump. */
  precision?: 'highp' | 'mediump';
}

export interface KernelResult {
  count: number;
  width: number;
  height: number;
  /** 4 floats per sample, in sample order. */
  data: Float32Array;
}

const MAX_WIDTH = 1024;
const INPUT_SLOTS = 4;

const VERTEX_SHADER = `#version 300 es
void main() {
  // One triangle covering the viewport.
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
`;

export function kernelSource(request: Pick<KernelRequest, 'kernel' | 'defines' | 'precision'>): string {
  const body = KERNELS.get(request.kernel);
  if (body === undefined) throw new Error(`no kernel "${request.kernel}" in shaders/tests/ (have: ${[...KERNELS.keys()].join(', ')})`);
  const precision = request.precision ?? 'highp';
  return [
    '#version 300 es',
    `precision ${precision} float;`,
    `precision ${precision} int;`,
    'precision highp sampler2D;',
    ...(request.defines ?? []).map((name) => `#define ${name}`),
    'uniform highp sampler2D stabilityInputs;',
    'layout(location = 0) out highp vec4 stabilityResult;',
    resolveIncludes(body),
    'void main() {',
    '  ivec2 cell = ivec2(gl_FragCoord.xy);',
    `  highp vec4 in0 = texelFetch(stabilityInputs, ivec2(cell.x * ${INPUT_SLOTS} + 0, cell.y), 0);`,
    `  highp vec4 in1 = texelFetch(stabilityInputs, ivec2(cell.x * ${INPUT_SLOTS} + 1, cell.y), 0);`,
    `  highp vec4 in2 = texelFetch(stabilityInputs, ivec2(cell.x * ${INPUT_SLOTS} + 2, cell.y), 0);`,
    `  highp vec4 in3 = texelFetch(stabilityInputs, ivec2(cell.x * ${INPUT_SLOTS} + 3, cell.y), 0);`,
    '  stabilityResult = kernel(in0, in1, in2, in3);',
    '}',
    '',
  ].join('\n');
}

export class GpuHarness {
  readonly gl: WebGL2RenderingContext;
  private readonly programs = new Map<string, WebGLProgram>();
  private readonly vertexArray: WebGLVertexArrayObject;

  constructor(canvas: HTMLCanvasElement | OffscreenCanvas = document.createElement('canvas')) {
    const gl = canvas.getContext('webgl2', {
      antialias: false,
      depth: false,
      preserveDrawingBuffer: true,
    }) as WebGL2RenderingContext | null;
    if (!gl) throw new Error('the stability harness needs WebGL2');
    if (!gl.getExtension('EXT_color_buffer_float'))
      throw new Error('the stability harness needs EXT_color_buffer_float (RGBA32F render targets)');
    this.gl = gl;
    this.vertexArray = gl.createVertexArray()!;
  }

  info(): {
    renderer: string;
    fragmentHighp: { precision: number; rangeMin: number; rangeMax: number };
    fragmentMediump: { precision: number; rangeMin: number; rangeMax: number };
  } {
    const gl = this.gl;
    const format = (type: number) => {
      const f = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, type)!;
      return { precision: f.precision, rangeMin: f.rangeMin, rangeMax: f.rangeMax };
    };
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    return {
      renderer: String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
      fragmentHighp: format(gl.HIGH_FLOAT),
      fragmentMediump: format(gl.MEDIUM_FLOAT),
    };
  }

  evaluate(request: KernelRequest): KernelResult {
    const gl = this.gl;
    if (request.inputs.length > INPUT_SLOTS) throw new Error(`at most ${INPUT_SLOTS} inputs per sample`);
    const count = Math.max(0, ...request.inputs.map((input) => input.length / 4));
    if (!Number.isInteger(count) || count === 0) throw new Error('inputs must be non-empty arrays of 4 floats per sample');
    for (const input of request.inputs) if (input.length !== count * 4) throw new Error('every input needs 4 floats per sample');
    const width = request.width ?? Math.min(count, MAX_WIDTH);
    const height = Math.ceil(count / width);

    const program = this.program(request);
    const packed = new Float32Array(width * INPUT_SLOTS * height * 4);
    request.inputs.forEach((input, slot) => {
      for (let i = 0; i < count; i++) {
        const texel = (Math.floor(i / width) * width * INPUT_SLOTS + (i % width) * INPUT_SLOTS + slot) * 4;
        for (let c = 0; c < 4; c++) packed[texel + c] = input[i * 4 + c];
      }
    });

    const inputTexture = gl.createTexture()!;
    const outputTexture = gl.createTexture()!;
    const framebuffer = gl.createFramebuffer()!;
    try {
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, inputTexture);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width * INPUT_SLOTS, height, 0, gl.RGBA, gl.FLOAT, packed);

      gl.bindTexture(gl.TEXTURE_2D, outputTexture);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, outputTexture, 0);
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`RGBA32F framebuffer incomplete (0x${status.toString(16)})`);

      gl.useProgram(program);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, inputTexture);
      gl.uniform1i(gl.getUniformLocation(program, 'stabilityInputs'), 0);
      this.setUniforms(program, request.uniforms ?? {});
      gl.viewport(0, 0, width, height);
      gl.disable(gl.BLEND);
      gl.disable(gl.DEPTH_TEST);
      gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
      gl.bindVertexArray(this.vertexArray);
      gl.drawArrays(gl.TRIANGLES, 0, 3);

      const pixels = new Float32Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, pixels);
      const error = gl.getError();
      if (error !== gl.NO_ERROR) throw new Error(`GL error 0x${error.toString(16)} while evaluating ${request.kernel}`);
      return { count, width, height, data: pixels.slice(0, count * 4) };
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(framebuffer);
      gl.deleteTexture(inputTexture);
      gl.deleteTexture(outputTexture);
    }
  }

  private program(request: KernelRequest): WebGLProgram {
    const source = kernelSource(request);
    let program = this.programs.get(source);
    if (program) return program;
    const gl = this.gl;
    const compile = (type: number, text: string) => {
      const shader = gl.createShader(type)!;
      gl.shaderSource(shader, text);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        const log = gl.getShaderInfoLog(shader);
        const numbered = text
          .split('\n')
          .map((line, i) => `${String(i + 1).padStart(4)} ${line}`)
          .join('\n');
        throw new Error(`kernel ${request.kernel} does not compile: ${log}\n${numbered}`);
      }
      return shader;
    };
    program = gl.createProgram()!;
    gl.attachShader(program, compile(gl.VERTEX_SHADER, VERTEX_SHADER));
    gl.attachShader(program, compile(gl.FRAGMENT_SHADER, source));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS))
      throw new Error(`kernel ${request.kernel} does not link: ${gl.getProgramInfoLog(program)}`);
    this.programs.set(source, program);
    return program;
  }

  private setUniforms(program: WebGLProgram, uniforms: Record<string, UniformValue>): void {
    const gl = this.gl;
    const active = new Map<string, WebGLActiveInfo>();
    const total = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < total; i++) {
      const info = gl.getActiveUniform(program, i)!;
      active.set(info.name.replace(/\[0\]$/, ''), info);
    }
    for (const [name, value] of Object.entries(uniforms)) {
      const info = active.get(name);
      if (!info) continue; // not used by this kernel (optimised out or not declared)
      const location = gl.getUniformLocation(program, info.size > 1 ? `${name}[0]` : name)!;
      const values = typeof value === 'boolean' ? [value ? 1 : 0] : typeof value === 'number' ? [value] : Array.from(value);
      switch (info.type) {
        case gl.FLOAT:
          gl.uniform1fv(location, values);
          break;
        case gl.FLOAT_VEC2:
          gl.uniform2fv(location, values);
          break;
        case gl.FLOAT_VEC3:
          gl.uniform3fv(location, values);
          break;
        case gl.FLOAT_VEC4:
          gl.uniform4fv(location, values);
          break;
        case gl.INT:
        case gl.BOOL:
          gl.uniform1iv(location, values.map(Math.trunc));
          break;
        default:
          throw new Error(`uniform ${name}: type 0x${info.type.toString(16)} not supported by the harness`);
      }
    }
  }
}
