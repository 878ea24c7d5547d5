import { PlanarMirrorError } from '../errors.js';
import { describeValue } from '../text/value-text.js';

/** The animation clock's range in seconds (the `time` attribute's). */
export const MAX_TIME = 1e9;

/**
 * The most frames one `drawFrames` call draws: a soak test of minutes at 60 fps. More is
 * almost surely a mistake (a count in milliseconds, Infinity) that would freeze the page.
 */
export const MAX_DRAW_FRAMES = 100_000;

/**
 * Checks `drawFrames(count, step)` before any frame is drawn: `count` a whole number from 0 to
 * `MAX_DRAW_FRAMES`, `step` a finite number of seconds ≥ 0 that keeps the clock (now at
 * `time`) within {@link MAX_TIME}. A NaN or infinite step would otherwise become the clock.
 *
 * @throws PlanarMirrorError naming the argument and the value
 */
export function checkDrawFrames(count: unknown, step: unknown, time: number): void {
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 0 || count > MAX_DRAW_FRAMES) {
    throw new PlanarMirrorError(
      `drawFrames: count ${describeValue(count)} must be a whole number from 0 to ${MAX_DRAW_FRAMES}`,
    );
  }
  if (typeof step !== 'number' || !Number.isFinite(step) || step < 0) {
    throw new PlanarMirrorError(`drawFrames: step ${describeValue(step)} must be a finite number of seconds, 0 or more`);
  }
  if (time + count * step > MAX_TIME) {
    throw new PlanarMirrorError(
      `drawFrames: ${count} steps of ${step} s from time ${time} would take the clock past ${MAX_TIME} s`,
    );
  }
}
