import { GLResources } from './gl-resources.js';
import { GLState } from './gl-state.js';

/** What one frame cost: read by the element's public `stats`. */
export interface FrameStats {
  drawCalls: number;
  triangles: number;
  /** Reflection passes drawn (one per visible mirror per recursion level). */
  reflectionPasses: number;
  /** Mirrors skipped because they faced away from the viewer or were outside the view. */
  mirrorsCulled: number;
  /** Objects skipped by frustum culling, over all passes. */
  objectsCulled: number;
}

/** A WebGL2 context with its state cache, resource counter and per-frame statistics. */
export class GLDevice {
  readonly state: GLState;
  readonly resources = new GLResources();
  readonly stats: FrameStats = { drawCalls: 0, triangles: 0, reflectionPasses: 0, mirrorsCulled: 0, objectsCulled: 0 };

  constructor(readonly gl: WebGL2RenderingContext) {
    this.state = new GLState(gl);
  }

  resetStats(): void {
    const stats = this.stats;
    stats.drawCalls = stats.triangles = stats.reflectionPasses = stats.mirrorsCulled = stats.objectsCulled = 0;
  }
}
