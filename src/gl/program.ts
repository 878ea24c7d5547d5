import { PlanarMirrorError } from '../errors.js';
import type { GLDevice } from './gl-device.js';
import { formatShaderError } from './shader-source-error.js';

/** Attribute locations shared by every program, so one vertex array works with all of them. */
export const ATTRIBUTE_POSITION = 0;
export const ATTRIBUTE_NORMAL = 1;
export const ATTRIBUTE_UV = 2;
export const ATTRIBUTE_COLOR = 3;
export const ATTRIBUTE_TANGENT = 4;
export const ATTRIBUTE_UV1 = 5;
/** Skinning: JOINTS_0 (unsigned integers), WEIGHTS_0, JOINTS_1, WEIGHTS_1. */
export const ATTRIBUTE_JOINTS0 = 6;
export const ATTRIBUTE_WEIGHTS0 = 7;
export const ATTRIBUTE_JOINTS1 = 8;
export const ATTRIBUTE_WEIGHTS1 = 9;

const ATTRIBUTE_NAMES: readonly (readonly [number, string])[] = [
  [ATTRIBUTE_POSITION, 'position'],
  [ATTRIBUTE_NORMAL, 'normal'],
  [ATTRIBUTE_UV, 'uv'],
  [ATTRIBUTE_COLOR, 'color'],
  [ATTRIBUTE_TANGENT, 'tangent'],
  [ATTRIBUTE_UV1, 'uv1'],
  [ATTRIBUTE_JOINTS0, 'joints0'],
  [ATTRIBUTE_WEIGHTS0, 'weights0'],
  [ATTRIBUTE_JOINTS1, 'joints1'],
  [ATTRIBUTE_WEIGHTS1, 'weights1'],
];

/** A linked program with its uniform locations looked up once. */
export class Program {
  readonly program: WebGLProgram;
  private readonly locations = new Map<string, WebGLUniformLocation | null>();
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    readonly label: string,
    vertexSource: string,
    fragmentSource: string,
  ) {
    const gl = device.gl;
    const vertex = compile(gl, gl.VERTEX_SHADER, `${label} vertex`, vertexSource);
    const fragment = compile(gl, gl.FRAGMENT_SHADER, `${label} fragment`, fragmentSource);
    const program = gl.createProgram();
    if (!program) throw new PlanarMirrorError(`could not create the ${label} program (is the context lost?)`);
    gl.attachShader(program, vertex);
    gl.attachShader(program, fragment);
    for (const [location, attribute] of ATTRIBUTE_NAMES) gl.bindAttribLocation(program, location, attribute);
    gl.linkProgram(program);
    gl.deleteShader(vertex);
    gl.deleteShader(fragment);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
      const log = gl.getProgramInfoLog(program) ?? '';
      gl.deleteProgram(program);
      throw new PlanarMirrorError(`${label} program failed to link: ${log}`);
    }
    this.program = device.resources.track(program, `the ${label} program`);
  }

  /** The location of a uniform (looked up once; null when the compiler removed it). */
  uniform(name: string): WebGLUniformLocation | null {
    let location = this.locations.get(name);
    if (location === undefined) {
      location = this.device.gl.getUniformLocation(this.program, name);
      this.locations.set(name, location);
    }
    return location;
  }

  use(): void {
    this.device.state.useProgram(this.program);
  }

  /** Deletes the program; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.device.state.forget(this.program);
    this.device.gl.deleteProgram(this.program);
    this.device.resources.release();
  }
}

function compile(gl: WebGL2RenderingContext, type: number, label: string, source: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new PlanarMirrorError(`could not create the ${label} shader (is the context lost?)`);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    throw new PlanarMirrorError(formatShaderError(label, source, log));
  }
  return shader;
}
