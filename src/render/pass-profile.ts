import { GLDevice } from '../gl/gl-device.js';

/** The kinds of pass a frame is made of, as the profile counts them (docs/BENCHMARKS.md). */
export type ProfiledPass = 'shadow' | 'clear' | 'main' | 'mask' | 'reset' | 'reflection' | 'sky' | 'gloss' | 'surface' | 'panel' | 'resolve';

/**
 * Where a frame's GPU time goes, pass by pass, for `npm run bench:profile` (not public API and
 * off by default: then each call is one branch). Enabled, every change of pass kind waits for
 * the GPU and charges the time since the last change to the kind that ran: on a software
 * rasterizer that is the work itself, on a GPU a serialised approximation. Also counts
 * each kind's scissored pixels, against which the mirrors' own screen area is set.
 */
export class PassProfile {
  enabled = false;
  /** Milliseconds per kind since {@link reset}. */
  readonly milliseconds = new Map<ProfiledPass, number>();
  /** Pixels of the scissor rectangles each kind drew in, since {@link reset}. */
  readonly pixels = new Map<ProfiledPass, number>();
  /** Triangles each kind drew (the vertex work), since {@link reset}. */
  readonly triangles = new Map<ProfiledPass, number>();
  private current: ProfiledPass | null = null;
  private since = 0;
  private trianglesSince = 0;
  private readonly pixel = new Uint8Array(4);

  /** The frame moves on to a pass of `kind` (null: the frame ended), over `pixels` pixels. */
  lap(gl: WebGL2RenderingContext, kind: ProfiledPass | null, pixels = 0): void {
    if (!this.enabled) return;
    this.waitForGPU(gl);
    const now = performance.now();
    // The context's frame statistics (reset with each renderer's frame, before its first lap).
    const triangles = GLDevice.of(gl)?.stats.triangles ?? 0;
    if (this.current !== null) {
      this.milliseconds.set(this.current, (this.milliseconds.get(this.current) ?? 0) + now - this.since);
      this.triangles.set(this.current, (this.triangles.get(this.current) ?? 0) + triangles - this.trianglesSince);
    }
    if (kind !== null) this.pixels.set(kind, (this.pixels.get(kind) ?? 0) + pixels);
    this.current = kind;
    this.since = now;
    this.trianglesSince = triangles;
  }

  /**
   * Waits until the GPU has done every command so far: a one-pixel read of the canvas (commands
   * run in order; WebGL's finish() does not wait in Chromium, and clientWaitSync may not block).
   */
  private waitForGPU(gl: WebGL2RenderingContext): void {
    const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read);
  }

  reset(): void {
    this.milliseconds.clear();
    this.pixels.clear();
    this.triangles.clear();
    this.current = null;
  }
}

/** The page's one profile (every renderer reports to it). */
export const passProfile = new PassProfile();
