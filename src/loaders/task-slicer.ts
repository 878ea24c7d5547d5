/** The longest a slice of loading work runs before it lets the page have the main thread. */
export const DEFAULT_SLICE_MS = 10;

/**
 * Cuts long work on the main thread into tasks of about `sliceMs`: the work asks {@link due}
 * between small steps and awaits {@link yield} when it is true, so input and rendering go on
 * while a 20 MB file is parsed (a browser counts a task over 50 ms as long). No worker: the same
 * code runs in the npm modules, the single-file bundle and the docs site. Each `yield()` checks
 * `signal`, so an aborted load stops within one slice.
 */
export class TaskSlicer {
  private sliceStart = performance.now();

  constructor(readonly signal?: AbortSignal, private readonly sliceMs = DEFAULT_SLICE_MS) {}

  /** Whether this slice has used its time: the work should await {@link yield} now. */
  get due(): boolean {
    return performance.now() - this.sliceStart >= this.sliceMs;
  }

  /**
   * Lets the event loop run (other tasks, input, a frame), then starts a new slice.
   * Rejects with `signal.reason` if the signal was aborted.
   */
  async yield(): Promise<void> {
    this.signal?.throwIfAborted();
    await yieldToEventLoop();
    this.signal?.throwIfAborted();
    this.sliceStart = performance.now();
  }
}

interface WithScheduler {
  scheduler?: { yield?: () => Promise<void> };
}

/**
 * Resolves in a later task: `scheduler.yield()` where there is one (Chromium: input and rendering
 * go first, and this work resumes ahead of other tasks), else a MessageChannel message (not
 * clamped to 4 ms as nested `setTimeout(0)` is, nor throttled in background tabs to 1 s).
 */
export function yieldToEventLoop(): Promise<void> {
  const scheduler = (globalThis as WithScheduler).scheduler;
  if (typeof scheduler?.yield === 'function') return scheduler.yield();
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(undefined);
  });
}
