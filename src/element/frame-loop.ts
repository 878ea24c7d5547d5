import { parseNumberInRange } from '../text/attribute-parsers.js';
import type { AttributeBinding } from './attribute-element.js';
import { MAX_TIME } from './draw-frames.js';
import { frameScheduler, type ScheduledFrame } from './frame-scheduler.js';

/** The longest step the clock takes between two frames (a tab in the background for minutes comes back one step on). */
const MAX_STEP = 0.1;

/**
 * The frame loop: draws a frame on request (one animation frame for any number of requests,
 * in the page's one animation-frame callback, frame-scheduler.ts), and keeps the animation
 * clock, which runs while the element is not `paused`, is on screen and the user has not asked
 * for reduced motion. `draw(seconds)` gets the time since the last frame drawn in this loop (0
 * after a pause), for easing the camera.
 *
 * Off screen nothing is drawn: a request waits until the element comes back into view, unless
 * `drawsOffScreen()` says a frame is owed now (the first one, which `load` announces). Coming
 * into view draws only what changed meanwhile; leaving it draws nothing.
 */
export class FrameLoop implements ScheduledFrame {
  /** The animation clock in seconds (the `time` attribute). */
  time = 0;
  paused = false;
  /** prefers-reduced-motion: reduce. */
  reducedMotion = false;
  private onScreen = true;
  /** A frame is asked of the scheduler. */
  private scheduled = false;
  /** A frame was asked for off screen: it is drawn on coming back into view. */
  private deferred = false;
  private lastFrame: number | null = null;
  private motionQuery: MediaQueryList | null = null;
  private intersection: IntersectionObserver | null = null;
  /** The `paused` and `time` attributes. */
  readonly bindings: ReadonlyMap<string, AttributeBinding>;

  /**
   * @param canDraw whether a frame can be drawn now (connected, with a renderer)
   * @param draw draws one frame; returns true while it wants another (the camera still easing)
   * @param visibility told when the element comes on screen (true) or leaves it (false)
   * @param drawsOffScreen whether a frame asked for off screen is to be drawn all the same
   */
  constructor(
    private readonly host: HTMLElement,
    private readonly canDraw: () => boolean,
    private readonly draw: (seconds: number) => boolean,
    private readonly visibility: (onScreen: boolean) => void,
    private readonly drawsOffScreen: () => boolean,
  ) {
    this.bindings = new Map<string, AttributeBinding>([
      ['paused', {
        read: () => this.paused,
        apply: (text) => {
          this.paused = text !== null;
          if (!this.paused) this.lastFrame = null;
        },
      }],
      ['time', { read: () => this.time, apply: (text) => (this.time = text === null ? 0 : parseNumberInRange(text, 'time', 0, MAX_TIME)) }],
    ]);
  }

  /** Whether the clock runs. */
  get animating(): boolean {
    return !this.paused && !this.reducedMotion && this.onScreen;
  }

  /** Starts listening to the motion preference (the element joined the page). */
  connect(): void {
    if (typeof matchMedia !== 'function') return;
    this.motionQuery = matchMedia('(prefers-reduced-motion: reduce)');
    this.reducedMotion = this.motionQuery.matches;
    this.motionQuery.addEventListener('change', this.onMotionPreference);
  }

  /** Watches whether the element is on screen (the clock stops off screen). */
  observe(): void {
    if (typeof IntersectionObserver !== 'function') return;
    this.intersection = new IntersectionObserver(this.onIntersection);
    this.intersection.observe(this.host);
  }

  /** Stops the loop and every observer. */
  stop(): void {
    this.cancel();
    this.lastFrame = null;
    this.intersection?.disconnect();
    this.intersection = null;
  }

  disconnect(): void {
    this.stop();
    this.motionQuery?.removeEventListener('change', this.onMotionPreference);
    this.motionQuery = null;
  }

  /** Cancels the frame asked for (a lost context), keeping the observers. */
  cancel(): void {
    if (this.scheduled) frameScheduler.cancel(this);
    this.scheduled = false;
    this.deferred = false;
  }

  request(): void {
    if (this.scheduled || !this.canDraw()) return;
    if (this.waitsForView()) {
      this.deferred = true;
      return;
    }
    this.scheduled = true;
    frameScheduler.request(this);
  }

  /** The scheduler's call: draws the frame asked for (ignored once cancelled). */
  runFrame(now: number): void {
    if (!this.scheduled) return;
    this.scheduled = false;
    // Asked for before the element left the screen (an animation's next frame): kept for its return.
    if (this.waitsForView()) {
      this.deferred = true;
      this.lastFrame = null;
      return;
    }
    const seconds = this.lastFrame === null ? 0 : Math.min(MAX_STEP, (now - this.lastFrame) / 1000);
    const animating = this.animating;
    if (animating) this.time += seconds;
    const moving = this.draw(seconds);
    this.lastFrame = animating || moving ? now : null;
    if (animating || moving) this.request();
  }

  /** Off screen with no frame owed: a frame asked for now waits until the element is back in view. */
  private waitsForView(): boolean {
    return !this.onScreen && !this.drawsOffScreen();
  }

  private readonly onIntersection = (entries: IntersectionObserverEntry[]): void => {
    const onScreen = entries[entries.length - 1].isIntersecting;
    if (onScreen === this.onScreen) return;
    this.onScreen = onScreen;
    this.visibility(onScreen);
    if (!onScreen) return;
    // Back in view: what was asked for meanwhile, or the animation, whose clock resumes.
    if (this.deferred || this.animating) {
      this.deferred = false;
      this.lastFrame = null;
      this.request();
    }
  };

  private readonly onMotionPreference = (event: MediaQueryListEvent): void => {
    this.reducedMotion = event.matches;
    this.request();
  };
}
