import { SharedContext } from '../gl/shared-context.js';

/** What the scheduler runs in an animation frame: an element's frame loop. */
export interface ScheduledFrame {
  runFrame(now: number): void;
}

/**
 * One `requestAnimationFrame` for the whole page, as model-viewer has: every element that asked
 * for a frame is drawn in the same callback, in the order asked, after the shared context has
 * chosen which element (if any) shows its canvas directly. A page of eight animated elements
 * makes one callback a frame, not eight, and their frames reach the screen together.
 * No allocation per frame: two arrays take turns.
 */
class FrameScheduler {
  private queued: ScheduledFrame[] = [];
  private running: ScheduledFrame[] = [];
  private handle = 0;

  /** Draws `frame` in the next animation frame (once, however often it is asked). */
  request(frame: ScheduledFrame): void {
    if (!this.queued.includes(frame)) this.queued.push(frame);
    this.wake();
  }

  /** Takes back a request (the element stopped or lost its context). */
  cancel(frame: ScheduledFrame): void {
    const index = this.queued.indexOf(frame);
    if (index >= 0) this.queued.splice(index, 1);
  }

  /** Asks for an animation frame even with no element to draw: which element shows the canvas is decided there. */
  wake(): void {
    if (this.handle === 0) this.handle = requestAnimationFrame(this.onAnimationFrame);
  }

  private readonly onAnimationFrame = (now: number): void => {
    this.handle = 0;
    // A change of presenter asks the elements concerned for a frame: they join this one.
    SharedContext.peek()?.choosePresenter();
    const batch = this.queued;
    this.queued = this.running;
    this.running = batch;
    // A frame that asks for the next one (an animation) goes into the other array meanwhile.
    for (let i = 0; i < batch.length; i++) batch[i].runFrame(now);
    batch.length = 0;
  };
}

/** The page's scheduler. */
export const frameScheduler = new FrameScheduler();
