import type { ReactiveController, ReactiveControllerHost } from 'lit';
import { frameScheduler, type ScheduledFrame } from './frame-scheduler.js';

/** What the loop draws for. */
export interface FrameLoopClient {
  /** Whether a frame can be drawn now (connected, with a renderer). */
  canDraw(): boolean;
  /** Draws one frame, `seconds` after the last; returns true while it wants another (the camera still easing). */
  drawFrame(seconds: number): boolean;
  /** The element came on screen (true) or left it (false). */
  visibilityChanged(onScreen: boolean): void;
  /** Whether a frame asked for off screen is to be drawn all the same (the first, which `load` announces). */
  owesFrameOffScreen(): boolean;
}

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
export class FrameLoop implements ScheduledFrame, ReactiveController {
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

  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement,
    private readonly client: FrameLoopClient,
  ) {
    host.addController(this);
  }

  /** `paused`: the clock stands still; unpaused, it resumes from now. */
  setPaused(paused: boolean): void {
    this.paused = paused;
    if (!paused) this.lastFrame = null;
  }

  /** The element joined the page: the motion preference and whether it is on screen are watched. */
  hostConnected(): void {
    this.connect();
    this.observe();
  }

  hostDisconnected(): void {
    this.disconnect();
  }

  /** Whether the clock runs. */
  get animating(): boolean {
    return !this.paused && !this.reducedMotion && this.onScreen;
  }

  private connect(): void {
    if (typeof matchMedia !== 'function') return;
    this.motionQuery = matchMedia('(prefers-reduced-motion: reduce)');
    this.reducedMotion = this.motionQuery.matches;
    this.motionQuery.addEventListener('change', this.onMotionPreference);
  }

  /** Watches whether the element is on screen (the clock stops off screen). */
  private observe(): void {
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

  private disconnect(): void {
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
    if (this.scheduled || !this.client.canDraw()) return;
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
    const moving = this.client.drawFrame(seconds);
    this.lastFrame = animating || moving ? now : null;
    if (animating || moving) this.request();
  }

  /** Off screen with no frame owed: a frame asked for now waits until the element is back in view. */
  private waitsForView(): boolean {
    return !this.onScreen && !this.client.owesFrameOffScreen();
  }

  private readonly onIntersection = (entries: IntersectionObserverEntry[]): void => {
    const onScreen = entries[entries.length - 1].isIntersecting;
    if (onScreen === this.onScreen) return;
    this.onScreen = onScreen;
    this.client.visibilityChanged(onScreen);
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
