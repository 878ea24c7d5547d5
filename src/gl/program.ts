import { PlanarMirrorError } from '../errors.js';
import type { GLDevice } from './gl-device.js';
import { ProgramReadiness } from './program-readiness.js';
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

/**
 * A linked program with its uniform locations looked up once. Made `deferred`, its compile and
 * link are not waited for: {@link settle} reads the link status once they have finished, and
 * {@link finish} (called before any other use) checks the link.
 */
export class Program {
  readonly program: WebGLProgram;
  private readonly locations = new Map<string, WebGLUniformLocation | null>();
  private disposed = false;
  /** Until {@link finish}: the shaders, for the error message of a failed link. */
  private shaders: { vertex: WebGLShader; fragment: WebGLShader; vertexSource: string; fragmentSource: string } | null;
  private readiness: ProgramReadiness | null = null;
  /** The link status, once read (null: not yet). */
  private linked: boolean | null = null;

  constructor(
    private readonly device: GLDevice,
    readonly label: string,
    vertexSource: string,
    fragmentSource: string,
    deferred = false,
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
    this.program = device.resources.track(program, `the ${label} program`);
    this.shaders = { vertex, fragment, vertexSource, fragmentSource };
    if (deferred) {
      this.readiness = new ProgramReadiness(gl, program);
      device.warm.track(this);
    } else {
      this.finish();
    }
  }

  /**
   * Whether the link status was read (by {@link settle}, once the compile had finished), or the
   * program {@link finish}ed: finishing then waits for nothing.
   */
  get settled(): boolean {
    return this.shaders === null || this.linked !== null;
  }

  /** Reads the link status if the compile has finished (never waiting long); true once read. */
  settle(): boolean {
    if (this.settled) return true;
    if (!this.readiness?.ready) return false;
    this.linked = this.device.gl.getProgramParameter(this.program, this.device.gl.LINK_STATUS) as boolean;
    return true;
  }

  /**
   * Checks the link (waiting for it, unless {@link settled}); throws the numbered source of a
   * shader that failed to compile, or the link's log, and the program is then disposed.
   * Done once; the constructor calls it unless `deferred`.
   */
  finish(): void {
    const shaders = this.shaders;
    if (shaders === null) return;
    this.shaders = null;
    this.readiness?.dispose();
    this.readiness = null;
    this.device.warm.forget(this);
    const gl = this.device.gl;
    const { vertex, fragment } = shaders;
    // One status asked for, the link's: each answer waits for the GPU process, and a shader
    // that failed to compile fails the link too (its own status then says which and why).
    const linked = this.linked ?? (gl.getProgramParameter(this.program, gl.LINK_STATUS) as boolean);
    try {
      if (!linked && !gl.isContextLost()) {
        const log = gl.getProgramInfoLog(this.program) ?? '';
        this.dispose();
        checkCompiled(gl, vertex, `${this.label} vertex`, shaders.vertexSource);
        checkCompiled(gl, fragment, `${this.label} fragment`, shaders.fragmentSource);
        throw new PlanarMirrorError(`${this.label} program failed to link: ${log}`);
      }
    } finally {
      gl.deleteShader(vertex);
      gl.deleteShader(fragment);
    }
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
    this.readiness?.dispose();
    this.device.warm.forget(this);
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
  return shader;
}

/** Throws the numbered source of `shader` with the compiler's log if it failed to compile. */
function checkCompiled(gl: WebGL2RenderingContext, shader: WebGLShader, label: string, source: string): void {
  if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return;
  throw new PlanarMirrorError(formatShaderError(label, source, gl.getShaderInfoLog(shader) ?? ''));
}
