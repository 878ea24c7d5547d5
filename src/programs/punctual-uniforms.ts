import type { Program } from '../gl/program.js';
import { MAX_PUNCTUAL_LIGHTS, type PunctualLightSet } from '../scene/punctual-lights.js';
import { withDefines } from '../shaders/shader-defines.js';

/** A fragment shader with its punctual-lights code on (punctual-chunk.ts), sized to {@link MAX_PUNCTUAL_LIGHTS}. */
export function withPunctualLights(fragment: string): string {
  return withDefines(fragment, 'PUNCTUAL_LIGHTS', `MAX_PUNCTUAL_LIGHTS ${MAX_PUNCTUAL_LIGHTS}`);
}

/** The punctual lights' uniforms of a program variant compiled with PUNCTUAL_LIGHTS (punctual-chunk.ts). */
export class PunctualUniforms {
  private readonly count: WebGLUniformLocation | null;
  private readonly positions: WebGLUniformLocation | null;
  private readonly directions: WebGLUniformLocation | null;
  private readonly colors: WebGLUniformLocation | null;
  private readonly cones: WebGLUniformLocation | null;

  constructor(program: Program) {
    this.count = program.uniform('uPunctualCount');
    this.positions = program.uniform('uPunctualPosition[0]');
    this.directions = program.uniform('uPunctualDirection[0]');
    this.colors = program.uniform('uPunctualColor[0]');
    this.cones = program.uniform('uPunctualCone[0]');
  }

  /** Uploads the set's lights (the program in use). */
  upload(gl: WebGL2RenderingContext, lights: PunctualLightSet): void {
    gl.uniform1i(this.count, lights.count);
    if (lights.count === 0) return;
    gl.uniform4fv(this.positions, lights.positions, 0, 4 * lights.count);
    gl.uniform4fv(this.directions, lights.directions, 0, 4 * lights.count);
    gl.uniform4fv(this.colors, lights.colors, 0, 4 * lights.count);
    gl.uniform2fv(this.cones, lights.cones, 0, 2 * lights.count);
  }
}
