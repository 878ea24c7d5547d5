import { messageOf } from '../errors.js';
import type { AnimationPlayer, PlayAnimationOptions } from './animation-player.js';
import { reportError } from './report-error.js';

/**
 * `<planar-mirror>`'s animation API, model-viewer's names: the `src` model's animations and how
 * they play (with the attributes `animation-name`, `autoplay`, `animation-crossfade-duration`
 * and `paused`).
 */
export interface PlanarMirrorAnimationAPI {
  /** The names of the `src` model's animations, in the file's order ([] without a model). */
  readonly availableAnimations: string[];
  /** The length in seconds of the animation `animation-name` chooses (0 without one). */
  readonly duration: number;
  /**
   * Where in that animation the model stands, in seconds; set it to scrub (clamped to
   * `duration`). A value that is not a finite number ≥ 0 is reported (a warning and an `error`
   * event) and the time kept.
   */
  currentTime: number;
  /**
   * The animation's speed against the element's clock: 1 as authored, 2 twice as fast,
   * negative backwards. A value that is not finite is reported and the speed kept.
   */
  timeScale: number;
  /**
   * Plays the `src` model's animation (`animation-name`'s, or its first): from where it stands,
   * or, with options or once finished, from its start; starts the element's clock. Fires `play`.
   *
   * @throws PlanarMirrorError for `repetitions` that is not a whole number from 1 (or Infinity),
   *   or a `pingpong` that is not a boolean (nothing changes)
   */
  play(options?: PlayAnimationOptions): void;
  /** Stops the animation where it stands, and the element's clock (`paused` reads true). Fires `pause`. */
  pause(): void;
}

/** Defines {@link PlanarMirrorAnimationAPI} on the element's prototype, each member the player's. */
export function defineAnimationAPI(prototype: HTMLElement, playerOf: (element: HTMLElement) => AnimationPlayer): void {
  const typed = (element: HTMLElement, name: string, value: unknown, set: (player: AnimationPlayer) => void): void => {
    try {
      set(playerOf(element));
    } catch (error) {
      reportError(element, { type: 'attribute', attribute: name, value: String(value), message: messageOf(error) });
    }
  };
  Object.defineProperties(prototype, {
    availableAnimations: { configurable: true, get(this: HTMLElement) { return playerOf(this).availableAnimations; } },
    duration: { configurable: true, get(this: HTMLElement) { return playerOf(this).duration; } },
    currentTime: {
      configurable: true,
      get(this: HTMLElement) { return playerOf(this).currentTime; },
      set(this: HTMLElement, value: number) { typed(this, 'currentTime', value, (player) => (player.currentTime = value)); },
    },
    timeScale: {
      configurable: true,
      get(this: HTMLElement) { return playerOf(this).timeScale; },
      set(this: HTMLElement, value: number) { typed(this, 'timeScale', value, (player) => (player.timeScale = value)); },
    },
    play: { configurable: true, writable: true, value(this: HTMLElement, options?: PlayAnimationOptions) { playerOf(this).play(options); } },
    pause: { configurable: true, writable: true, value(this: HTMLElement) { playerOf(this).pause(); } },
  });
}
