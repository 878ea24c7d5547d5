import { GLResources } from './gl-resources.js';
import { GLState } from './gl-state.js';
import { GpuCache } from './gpu-cache.js';
import { isSoftwareRenderer, rendererName } from './software-rasterizer.js';
import { WarmBudget } from './warm-budget.js';

/** What one frame cost: read by the element's public `stats`. */
export interface FrameStats {
  drawCalls: number;
  triangles: number;
  /** Reflection passes drawn (one per visible mirror per recursion level). */
  reflectionPasses: number;
  /** Mirrors skipped because they faced away from the viewer or were outside the view. */
  mirrorsCulled: number;
  /** Objects skipped by frustum culling, over all passes (the shadow pass's light frustum included). */
  objectsCulled: number;
  /** Parts of objects (a glTF model's primitives) skipped by frustum culling, over all passes. */
  partsCulled: number;
  /**
   * Draws of one geometry in equal materials that were drawn together, one instanced draw per
   * group per pass (render/copy-groups.ts): each draw counts here, its group once in `drawCalls`.
   */
  gatheredDraws: number;
  /** 1 when the shadow map was drawn this frame, 0 when last frame's still held (nothing moved). */
  shadowPasses: number;
  /**
   * Bytes the textures on the context take now, mip levels included: 4 a texel (and a third
   * more for the mipmaps) for an RGBA8 image, 1 a texel for a KTX2 one transcoded to ASTC, BC7
   * or ETC2. Not a per-frame cost: shared by every element on the page.
   */
  textureBytes: number;
}

/** The device of each context: renderers on one context share it (and its cache). */
const devices = new WeakMap<WebGL2RenderingContext, GLDevice>();

/**
 * A WebGL2 context with its state cache, its GPU cache (the one owner of every GPU object made
 * on it), a resource counter and per-frame statistics.
 */
export class GLDevice {
  readonly state: GLState;
  readonly resources = new GLResources();
  readonly cache: GpuCache = new GpuCache(this);
  /** What the frame being drawn may wait for (the element's unseen first frames: one upload, no compile). */
  readonly warm = new WarmBudget();
  readonly stats: FrameStats = { drawCalls: 0, triangles: 0, reflectionPasses: 0, mirrorsCulled: 0, objectsCulled: 0, partsCulled: 0, gatheredDraws: 0, shadowPasses: 0, textureBytes: 0 };

  private samplesLimit = -1;
  private anisotropyLimit = -1;
  private software: boolean | null = null;
  private multiDrawExtension: WEBGL_multi_draw | null | undefined;

  private constructor(readonly gl: WebGL2RenderingContext) {
    this.state = new GLState(gl);
  }

  /** The most samples a multisampled buffer may have here (MAX_SAMPLES; 4 at least in WebGL2). */
  get maxSamples(): number {
    if (this.samplesLimit < 0) this.samplesLimit = (this.gl.getParameter(this.gl.MAX_SAMPLES) as number | null) ?? 0;
    return this.samplesLimit;
  }

  /**
   * The most anisotropy a texture may have here (0: EXT_texture_filter_anisotropic is missing).
   * Asked once: each `getExtension` / `getParameter` waits for the GPU process, which, with a
   * texture upload before it in the queue, waited for that upload (issue #30).
   */
  get maxAnisotropy(): number {
    if (this.anisotropyLimit < 0) {
      const extension = this.gl.getExtension('EXT_texture_filter_anisotropic');
      this.anisotropyLimit = extension ? ((this.gl.getParameter(extension.MAX_TEXTURE_MAX_ANISOTROPY_EXT) as number | null) ?? 0) : 0;
    }
    return this.anisotropyLimit;
  }

  /** `WEBGL_multi_draw`, or null where the context lacks it (asked on the first ranged draw). */
  get multiDraw(): WEBGL_multi_draw | null {
    if (this.multiDrawExtension === undefined) this.multiDrawExtension = this.gl.getExtension('WEBGL_multi_draw');
    return this.multiDrawExtension;
  }

  /** Whether the GPU is a software rasterizer (SwiftShader, llvmpipe…), where every sample costs CPU time. */
  get softwareRasterizer(): boolean {
    this.software ??= isSoftwareRenderer(rendererName(this.gl));
    return this.software;
  }

  /** The device of `gl`, or undefined when none was made. */
  static of(gl: WebGL2RenderingContext): GLDevice | undefined {
    return devices.get(gl);
  }

  /**
   * A new device for `gl`, replacing its old one (a restored context has none of the old
   * objects: fresh state, cache and counters).
   */
  static create(gl: WebGL2RenderingContext): GLDevice {
    const device = new GLDevice(gl);
    devices.set(gl, device);
    return device;
  }

  /** Frees every GPU object on the device and forgets it; safe to call twice. */
  dispose(): void {
    this.cache.dispose();
    if (devices.get(this.gl) === this) devices.delete(this.gl);
  }

  resetStats(): void {
    const stats = this.stats;
    stats.drawCalls = stats.triangles = stats.reflectionPasses = stats.mirrorsCulled = stats.objectsCulled = stats.partsCulled = stats.gatheredDraws = stats.shadowPasses = 0;
  }
}
