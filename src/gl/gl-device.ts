import { GLResources } from './gl-resources.js';
import { GLState } from './gl-state.js';
import { MeshCache } from './mesh-cache.js';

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
  /** 1 when the shadow map was drawn this frame, 0 when last frame's still held (nothing moved). */
  shadowPasses: number;
}

/** A WebGL2 context with its state cache, resource counter and per-frame statistics. */
export class GLDevice {
  readonly state: GLState;
  readonly resources = new GLResources();
  /** Geometry on the GPU, shared by every object (and element) that draws the same MeshData. */
  readonly meshes: MeshCache = new MeshCache(this);
  readonly stats: FrameStats = { drawCalls: 0, triangles: 0, reflectionPasses: 0, mirrorsCulled: 0, objectsCulled: 0, shadowPasses: 0 };

  /** GPU objects shared by every renderer on this context (programs, shadow maps), by key. */
  private readonly sharedObjects = new Map<string, { dispose(): void }>();

  constructor(readonly gl: WebGL2RenderingContext) {
    this.state = new GLState(gl);
  }

  /**
   * The object shared under `key` on this context, created by `create` on first use. Several
   * renderers (one per element) draw in turn on one context, so each program or shadow map is
   * made once; {@link disposeShared} frees them.
   */
  shared<T extends { dispose(): void }>(key: string, create: () => T): T {
    let object = this.sharedObjects.get(key);
    if (object === undefined) {
      object = create();
      this.sharedObjects.set(key, object);
    }
    return object as T;
  }

  /**
   * Frees the shared objects that `which` selects, every one when it is omitted (the
   * context's last user is gone, or it was lost).
   */
  disposeShared(which?: (object: { dispose(): void }) => boolean): void {
    for (const [key, object] of this.sharedObjects) {
      if (which && !which(object)) continue;
      object.dispose();
      this.sharedObjects.delete(key);
    }
  }

  /** How many shared objects (programs, shadow maps) live on this context. */
  get sharedCount(): number {
    return this.sharedObjects.size;
  }

  resetStats(): void {
    const stats = this.stats;
    stats.drawCalls = stats.triangles = stats.reflectionPasses = stats.mirrorsCulled = stats.objectsCulled = stats.shadowPasses = 0;
  }
}
