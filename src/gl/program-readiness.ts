import { GpuFence } from './gpu-fence.js';

/** KHR_parallel_shader_compile's query (the same in every implementation). */
const COMPLETION_STATUS_KHR = 0x91b1;

/** Whether each context has KHR_parallel_shader_compile (asked once: the answer waits for the GPU process). */
const parallel = new WeakMap<WebGL2RenderingContext, boolean>();

/**
 * Whether a program's compile and link have finished, asked without waiting for them
 * (three.js's `compileAsync` idea). With KHR_parallel_shader_compile the driver says so
 * (COMPLETION_STATUS_KHR); without it (SwiftShader in Chromium here has none) a fence after
 * `linkProgram` says when the GPU process has run it, after which the link status waits for
 * little. Until then the main thread is free: the compile runs in the GPU process's own time.
 */
export class ProgramReadiness {
  private fence: GpuFence | null = null;
  private done = false;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly program: WebGLProgram,
  ) {
    if (!hasParallelCompile(gl)) {
      this.fence = new GpuFence(gl);
      this.fence.insert();
    }
  }

  /** Whether the compile and link have finished (never waits; true on a lost context). */
  get ready(): boolean {
    if (this.done) return true;
    const gl = this.gl;
    if (this.fence !== null) this.done = this.fence.done;
    else this.done = gl.isContextLost() || (gl.getProgramParameter(this.program, COMPLETION_STATUS_KHR) as boolean | null) !== false;
    if (this.done) this.dispose();
    return this.done;
  }

  /** Deletes the fence, if any; safe to call twice. */
  dispose(): void {
    this.fence?.dispose();
    this.fence = null;
  }
}

function hasParallelCompile(gl: WebGL2RenderingContext): boolean {
  let has = parallel.get(gl);
  if (has === undefined) {
    has = gl.getExtension('KHR_parallel_shader_compile') !== null;
    parallel.set(gl, has);
  }
  return has;
}
