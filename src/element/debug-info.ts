import { SharedContext } from '../gl/shared-context.js';
import type { Renderer } from '../render/renderer.js';
import { ElementView } from './element-view.js';

// Diagnostics of the page's one WebGL context, for tests and benchmarks: not part of the public
// API (the package does not export it; tests/browser/pages/blank.html puts it on `window`).

/** What {@link debugInfo} reports about the shared context (tests, diagnostics). */
export interface PlanarMirrorDebugInfo {
  /** The WebGL2 context every element draws with. */
  gl: WebGL2RenderingContext;
  /** GPU objects created and deleted on it since it was made (or last restored). */
  created: number;
  deleted: number;
  live: number;
  /** Bytes of scene data on the GPU: mesh buffers and textures with their mipmaps (render targets and programs not counted). */
  dataBytes: number;
  /** Geometries on the GPU (each shared by every object that draws it). */
  meshes: number;
  /** Elements drawing with it now. */
  elements: number;
  /** Objects shared by every element on it: programs, the environment maps and shadow maps (one per size in use). */
  sharedObjects: number;
}

/** {@link PlanarMirrorDebugInfo} now, or null before the first element connected (or without WebGL2). */
export function debugInfo(): PlanarMirrorDebugInfo | null {
  const shared = SharedContext.peek();
  if (!shared) return null;
  const resources = shared.device.resources;
  return {
    gl: shared.device.gl,
    created: resources.created,
    deleted: resources.deleted,
    live: resources.live,
    dataBytes: resources.dataBytes,
    meshes: shared.meshCount,
    elements: ElementView.live,
    sharedObjects: shared.sharedObjectCount,
  };
}


/** The renderer a `<planar-mirror>` draws with while it draws (tests set its settings and read its camera). */
export function rendererOf(element: Element): Renderer | null {
  const core = (element as unknown as { core?: { view: { renderer: Renderer | null } } }).core;
  return core?.view.renderer ?? null;
}

/** Resolves once the simplified levels of every mesh asked for so far are made (tests draw after it, for frames that do not change when they arrive). */
export { detailLevelsSettled } from '../scene/detail-library.js';
