import type { Renderer } from '../render/renderer.js';
import type { Scene } from '../scene/scene.js';
import { FailureReporter } from './failure-reporter.js';

/**
 * Runs the two steps of a frame that call the page's code (scene objects' `update()` and, in
 * the renderer, their `draw()`) so that an exception is reported, not thrown into the
 * animation loop: type 'scene' for update, 'render' for drawing, each once while it repeats.
 */
export class FrameGuard {
  private readonly updates: FailureReporter;
  private readonly draws: FailureReporter;

  constructor(host: HTMLElement) {
    this.updates = new FailureReporter(host, 'scene');
    this.draws = new FailureReporter(host, 'render');
  }

  /** Advances the scene; a throw is reported and the frame is drawn anyway (the other objects moved). */
  update(scene: Scene, time: number): void {
    try {
      scene.update(time);
      this.updates.succeeded();
    } catch (error) {
      this.updates.failed(error);
    }
  }

  /** Draws the frame; false when it threw (reported): the last frame stays shown. */
  render(renderer: Renderer): boolean {
    try {
      renderer.render();
      this.draws.succeeded();
      return true;
    } catch (error) {
      this.draws.failed(error);
      return false;
    }
  }
}
