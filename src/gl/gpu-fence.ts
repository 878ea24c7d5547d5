/**
 * A mark in the command stream that says, without waiting, whether the GPU has run everything
 * before it (a WebGL2 fence sync). The element's first frames use it: drawn unseen, their set-up
 * (shader compiles, the environment's prefilter, texture uploads) runs while the page goes on,
 * and the frame shown waits for none of it. On a software rasterizer with software compositing
 * (SwiftShader with --disable-gpu) the browser reads a drawn canvas back at its next commit, and
 * that read waited 2-6 s for the set-up in one task (issue #30).
 */
export class GpuFence {
  private sync: WebGLSync | null = null;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  /** Marks the commands issued so far (replacing an earlier mark) and sends them to the GPU. */
  insert(): void {
    this.dispose();
    this.sync = this.gl.fenceSync(this.gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    this.gl.flush();
  }

  /**
   * Whether the marked commands have all run (true with no mark, and on a lost context, which
   * runs nothing more). Never waits: the browser updates the answer between tasks.
   */
  get done(): boolean {
    if (this.sync === null) return true;
    const status = this.gl.getSyncParameter(this.sync, this.gl.SYNC_STATUS) as number | null;
    if (status !== null && status !== this.gl.SIGNALED) return false;
    this.dispose();
    return true;
  }

  /** Deletes the mark; safe to call twice. */
  dispose(): void {
    if (this.sync === null) return;
    this.gl.deleteSync(this.sync);
    this.sync = null;
  }
}
