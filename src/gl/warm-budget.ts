/**
 * What a frame drawn unseen before the element's first (first-frame-gate.ts) may wait for:
 * at most one new texture upload, and no shader compile. On this project's 2-core machine a
 * 3.9 MB textured model's three images took 2.4 s of one task (`texImage2D` of an ImageBitmap,
 * its mipmaps, and a query behind them), and the lit program's compile 1.1 s, waited for in
 * `getProgramParameter` (issue #30). A limited frame leaves out a texture past its budget, and
 * a draw whose program is still compiling (program-readiness.ts); {@link deferred} then says it
 * is to be drawn again, unseen, once the GPU has caught up, until one leaves nothing out. Every
 * other frame uploads and compiles what it needs at once, as before.
 */
export class WarmBudget {
  private uploadsLeft = Number.POSITIVE_INFINITY;
  /** Programs compiling unwaited for, until their link status is read (program.ts). */
  private readonly settling = new Set<Settling>();
  /** Large images going up a strip a frame (texture-strips.ts). */
  private readonly streaming = new Set<Streaming>();
  /** Whether the frame being drawn is limited: new programs compile without being waited for. */
  limited = false;
  /** Whether something was left out since the last {@link limit}: that frame is not the scene as it is. */
  deferred = false;
  /**
   * What the last limited frame (or {@link pump}) waited for: `textures` (an upload past the
   * budget, or a strip of a large image), `shaders` (a program still compiling), or null: nothing
   * (the element's `progress` names it before the first frame).
   */
  waited: WarmWait | null = null;

  /**
   * Whether mesh draws are left out now: once a limited frame has left something out it is
   * drawn again anyway, so the rest of it is not worth the GPU's time (a software rasterizer's
   * full frame: the reflection and main passes of a 100,800-triangle model cost seconds here).
   */
  get skipsDraws(): boolean {
    return this.limited && this.deferred;
  }

  /** From now on, at most `uploads` new textures and no compile waited for (until {@link lift}). */
  limit(uploads: number): void {
    this.limited = true;
    this.uploadsLeft = uploads;
    this.deferred = false;
    this.waited = null;
    // Before the frame issues anything: a status read now waits for no draw or upload of it.
    for (const program of this.settling) if (program.settle()) this.settling.delete(program);
  }

  /** `program` compiles unwaited for: {@link limit} reads its status once it is ready. */
  track(program: Settling): void {
    this.settling.add(program);
  }

  /** `strips` go up one a frame, by {@link pump}. */
  stream(strips: Streaming): void {
    this.streaming.add(strips);
  }

  /** `strips` are all up, or their texture is gone. */
  forgetStream(strips: Streaming): void {
    this.streaming.delete(strips);
  }

  /**
   * Sends one strip of a large image, if one is going up; true when it did (the element then
   * draws no frame this animation frame: the strip is its work, and a frame drawn without the
   * image would be drawn again anyway).
   */
  pump(): boolean {
    for (const strips of this.streaming) {
      this.waited = 'textures';
      strips.next();
      if (strips.done) this.streaming.delete(strips);
      return true;
    }
    return false;
  }

  /** `program` is finished or gone. */
  forget(program: Settling): void {
    this.settling.delete(program);
  }

  /** No limit again. */
  lift(): void {
    this.limited = false;
    this.uploadsLeft = Number.POSITIVE_INFINITY;
  }

  /** Whether one more new texture may be uploaded now (it is counted); false records {@link deferred}. */
  takeUpload(): boolean {
    if (this.uploadsLeft <= 0) {
      this.deferred = true;
      this.waited ??= 'textures';
      return false;
    }
    this.uploadsLeft--;
    return true;
  }

  /** A draw was left out (its program still compiles). */
  defer(): void {
    this.deferred = true;
    this.waited ??= 'shaders';
  }
}

/** What a frame before the element's first waited for ({@link WarmBudget.waited}). */
export type WarmWait = 'textures' | 'shaders';

/** A program compiling unwaited for (program.ts). */
export interface Settling {
  /** Reads the link status if the compile has finished (so the read waits for little); true once read. */
  settle(): boolean;
}

/** A large image going up a strip at a time (texture-strips.ts). */
export interface Streaming {
  readonly done: boolean;
  /** Sends the next strip. */
  next(): void;
}
