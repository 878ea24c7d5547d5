import type { ElementCore } from './element-core.js';
import type { HotspotUpdate, PositionAndNormal } from './hotspots.js';

/**
 * `<planar-mirror>`'s methods of model-viewer's that its parts answer: the frame as a file,
 * the hotspots, picking a point of the model.
 */
export interface PlanarMirrorViewerAPI {
  /**
   * Draws a frame now and returns it as an image file (model-viewer's `toBlob`): PNG unless
   * `mimeType` names another type the browser encodes (`image/jpeg`, `image/webp`), at
   * `qualityArgument` (0..1) for the lossy ones.
   *
   * @throws PlanarMirrorError (the promise rejects) when there is no frame to encode (no WebGL2, not yet started)
   */
  toBlob(options?: { mimeType?: string; qualityArgument?: number }): Promise<Blob>;
  /** Moves the hotspot of slot `name` (model-viewer's updateHotspot: `position` and `normal` as data-position / data-normal text). */
  updateHotspot(config: HotspotUpdate): void;
  /**
   * The `src` model's surface under a point of the element (`x`, `y` in CSS pixels from its
   * top-left corner): position and normal in the model's own space, ready for a hotspot's
   * data-position and data-normal; null where the point shows no part of the model, or before
   * the first frame.
   */
  positionAndNormalFromPoint(x: number, y: number): PositionAndNormal | null;
  /** The names of the `src` model's material variants (KHR_materials_variants), in the file's order, for `variant-name` ([] without). */
  readonly availableVariants: string[];
}

/** Defines {@link PlanarMirrorViewerAPI} on the element's prototype, each method its parts'. */
export function defineViewerAPI(prototype: HTMLElement, coreOf: (element: HTMLElement) => ElementCore): void {
  const methods: Omit<PlanarMirrorViewerAPI, 'availableVariants'> & ThisType<HTMLElement> = {
    toBlob(options = {}) {
      const core = coreOf(this);
      core.drawFrame(0);
      return core.view.toBlob(options.mimeType ?? 'image/png', options.qualityArgument);
    },
    updateHotspot(config) {
      coreOf(this).hotspots.update(config);
    },
    positionAndNormalFromPoint(x, y) {
      const core = coreOf(this);
      const renderer = core.view.renderer;
      if (!renderer) return null;
      return core.hotspots.pick(renderer.camera, core.viewport.cssWidth, core.viewport.cssHeight, core.stage.model, x, y);
    },
  };
  for (const [name, value] of Object.entries(methods)) Object.defineProperty(prototype, name, { configurable: true, writable: true, value });
  Object.defineProperty(prototype, 'availableVariants', {
    configurable: true,
    get(this: HTMLElement): string[] {
      return coreOf(this).variants.available;
    },
  });
}
