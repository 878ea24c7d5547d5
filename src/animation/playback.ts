/** What one {@link Playback.advance} crossed: repetitions begun anew, and whether the last one ended. */
export interface PlaybackStep {
  /** How many times the clip wrapped round (each is a `loop` event). */
  loops: number;
  /** The last repetition ended in this step (the `finished` event). */
  finished: boolean;
}

const step: PlaybackStep = { loops: 0, finished: false };

/**
 * Where a clip of `duration` seconds stands as it plays `repetitions` times (Infinity: for
 * ever), straight or back and forth (`pingpong`: every second repetition runs backwards):
 * `elapsed` is the time played since the start, any sign (a negative time scale plays it
 * backwards), and {@link Playback.localTime} the clip time it shows. Pure arithmetic on one number, so
 * that the element's clock and `drawFrames` give the same pose for the same times.
 */
export class Playback {
  elapsed = 0;
  /** The repetition `elapsed` is in (0 for the first). */
  private repetition = 0;
  private ended = false;
  /** A seek to the very end: it shows the last key (until it plays on). */
  private atEnd = false;

  constructor(
    readonly duration: number,
    readonly repetitions = Infinity,
    readonly pingpong = false,
  ) {}

  /** Whether the last repetition has played (finite repetitions only). */
  get finished(): boolean {
    return this.ended;
  }

  /** Starts again from `time` seconds into the first repetition. */
  seek(time: number): void {
    this.elapsed = Math.min(Math.max(time, 0), this.duration);
    this.repetition = 0;
    this.ended = false;
    this.atEnd = this.elapsed === this.duration && this.duration > 0;
  }

  /**
   * Plays `seconds` on (negative: back). Finite repetitions stop at either end of their span;
   * the returned step (reused: read it before the next call) says what was crossed.
   */
  advance(seconds: number): PlaybackStep {
    step.loops = 0;
    step.finished = false;
    if (this.ended || seconds === 0) return step;
    this.atEnd = false;
    // Infinity repetitions (or a clip of no length played for ever) have no end.
    const span = this.duration * this.repetitions;
    let elapsed = this.elapsed + seconds;
    if (Number.isFinite(span) && (elapsed >= span || (elapsed <= 0 && seconds < 0))) {
      elapsed = elapsed >= span ? span : 0;
      this.ended = true;
      step.finished = true;
    }
    this.elapsed = elapsed;
    const repetition = this.repetitionOf(elapsed);
    step.loops = Math.abs(repetition - this.repetition);
    this.repetition = repetition;
    return step;
  }

  /** The time in the clip that `elapsed` shows: wrapped, and mirrored in pingpong's backward repetitions. */
  localTime(): number {
    const d = this.duration;
    if (!(d > 0)) return 0;
    const repetition = this.repetitionOf(this.elapsed);
    const local = this.elapsed - repetition * d;
    return this.pingpong && repetition % 2 !== 0 ? d - local : local;
  }

  /**
   * The repetition `elapsed` falls in. The end of the span counts to the repetition it ends, so
   * a finished clip shows its last key, not the first of a repetition that never plays.
   */
  private repetitionOf(elapsed: number): number {
    const d = this.duration;
    if (!(d > 0)) return 0;
    const r = Math.floor(elapsed / d);
    return (this.ended || this.atEnd) && elapsed > 0 && elapsed === r * d ? r - 1 : r;
  }
}
