/**
 * What the element does with a frame asked for before its first one is shown: nothing
 * (`skip`), draw it unseen, show the unseen frame drawn last (`reveal`: its commands have run,
 * so showing it waits for nothing), or draw it and show it (`seen`).
 */
export type FirstFrameStep = 'skip' | 'unseen' | 'reveal' | 'seen';

/**
 * The element's frames until the first is shown: the scene is drawn once unseen (its canvas
 * hidden, or not copied), so that the GPU's set-up for it (shader compiles, the environment's
 * prefilter, texture and mesh uploads) runs in the GPU's own time; frames asked for meanwhile
 * are skipped, and once the GPU has caught up (a fence, polled each animation frame: the main
 * thread never waits for it) that frame is revealed as it is, or drawn again where it cannot be
 * (the view says: another element drew over it). While a `src` model loads, the empty
 * stage is drawn unseen once (the set-up then overlaps the download) and nothing more until the
 * model is on the stage. Once a frame is shown every frame is drawn as before.
 */
export class FirstFrameGate {
  /** A frame was shown: every frame is drawn seen from now on. */
  private shown = false;
  /** An unseen frame of the scene as it is now was drawn. */
  private warmed = false;
  /** Something was asked to be drawn after that unseen frame: the first frame shown is drawn afresh. */
  private stale = false;

  /**
   * What to do with the frame asked for now. `modelPending`: a `src` model still loads;
   * `gpuBusy`: the GPU has not yet run the last unseen frame's commands.
   */
  step(modelPending: boolean, gpuBusy: boolean): FirstFrameStep {
    if (this.shown) return 'seen';
    if (gpuBusy) return 'skip';
    if (!this.warmed) return 'unseen';
    if (modelPending) return 'skip';
    return this.stale ? 'seen' : 'reveal';
  }

  drewUnseen(): void {
    this.warmed = true;
    this.stale = false;
  }

  drewSeen(): void {
    this.shown = true;
  }

  /** What the first frame shows changed (the model arrived): it is drawn unseen again first. */
  changed(): void {
    this.warmed = false;
  }

  /**
   * A frame was asked for (an attribute, the camera, the canvas moved into the element's box):
   * the unseen frame may no longer be what is to be shown, so the first frame is drawn afresh
   * (and its commit waits for the GPU, as every later frame's does) rather than revealed.
   */
  invalidate(): void {
    if (this.warmed) this.stale = true;
  }
}
