import { messageOf } from '../errors.js';
import { reportError, type PlanarMirrorErrorDetail } from './report-error.js';

/**
 * Reports a failure that may repeat every frame (a scene object's `update()` or `draw()` that
 * throws) once, then stays quiet while the same failure repeats: 60 identical warnings a second
 * help nobody. A different message is reported again, and so is the same one after a frame in
 * which it did not happen ({@link succeeded}). Allocates only when something failed.
 */
export class FailureReporter {
  private lastMessage: string | null = null;

  constructor(
    private readonly host: HTMLElement,
    private readonly type: PlanarMirrorErrorDetail['type'],
  ) {}

  /** Reports `error` unless it is the failure reported last, with no success since. */
  failed(error: unknown): void {
    const message = messageOf(error);
    if (message === this.lastMessage) return;
    this.lastMessage = message;
    reportError(this.host, { type: this.type, message });
  }

  /** The step worked: the next failure, even the same one, is news. */
  succeeded(): void {
    this.lastMessage = null;
  }
}
