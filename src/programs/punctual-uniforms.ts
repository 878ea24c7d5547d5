import type { Program } from '../gl/program.js';
import type { PunctualShading, PunctualUploader } from '../extension-code.js';
import { MAX_PUNCTUAL_LIGHTS, type PunctualLightSet } from '../scene/punctual-lights.js';
import { PUNCTUAL_LIT_CHUNK, PUNCTUAL_SURFACE_CHUNK } from '../shaders/punctual-chunk.js';
import { withChunkBeforeMain, withDefines } from '../shaders/shader-defines.js';

// In the glTF pipeline's lazy chunk (install-extension-code.ts): a page that never reads a glTF
// model with lights does not download the lights' shader code.

/** A fragment shader with the punctual lights' `chunk` compiled in (punctual-chunk.ts), sized to {@link MAX_PUNCTUAL_LIGHTS}. */
function withPunctualLights(fragment: string, chunk: string): string {
  return withChunkBeforeMain(withDefines(fragment, 'PUNCTUAL_LIGHTS', `MAX_PUNCTUAL_LIGHTS ${MAX_PUNCTUAL_LIGHTS}`), chunk);
}

/** The punctual lights' uniforms of a program variant compiled with PUNCTUAL_LIGHTS (punctual-chunk.ts). */
class PunctualUniforms implements PunctualUploader {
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

/** KHR_lights_punctual's shading, as the lit and surface programs take it (extension-code.ts). */
export const PUNCTUAL_SHADING: PunctualShading = {
  lit: (fragment) => withPunctualLights(fragment, PUNCTUAL_LIT_CHUNK),
  diffuse: (fragment) => withPunctualLights(fragment, PUNCTUAL_SURFACE_CHUNK),
  uniforms: (program) => new PunctualUniforms(program),
};
