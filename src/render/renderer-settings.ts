import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { noGroundProjection, type GroundProjection } from '../scene/ground-projection.js';
import { defaultLighting, type LightingSettings } from '../scene/lighting.js';

/** How reflections are kept inside their mirrors. */
export type MaskingMode = 'stencil' | 'none';
export const MASKING_MODES: readonly MaskingMode[] = ['stencil', 'none'];

/** The deepest recursion drawn. The 8-bit stencil could count to 255; cost grows far sooner. */
export const MAX_RECURSION = 8;

/** Renderer settings that the element's attributes drive. */
export interface RendererSettings {
  masking: MaskingMode;
  /** Bounces drawn, 1..{@link MAX_RECURSION}. */
  recursion: number;
  shadows: boolean;
  shadowMapSize: number;
  /**
   * The background: the canvas's clear colour, sRGB premultiplied by its alpha (as the canvas
   * holds it); (0, 0, 0, 0), the default, is transparent. Mirrors paint it behind their
   * reflections too.
   */
  clearColor: [number, number, number, number];
  /** Draws the environment behind everything, in the main view and every reflection. */
  sky: boolean;
  /** skybox-height's ground-projected sky (height 0: the sky at infinity), in every pass the sky is drawn in. */
  groundProjection: GroundProjection;
  /** The sun, the environment's intensity and the exposure. */
  lighting: LightingSettings;
  /**
   * Scissor each reflection to its mirror's screen rectangle (and cull objects against it).
   * True by default; turning it off changes no pixel, only the cost. A testing aid: without
   * it the stencil alone keeps each reflection inside its mirror, so a test can show it does.
   */
  scissor: boolean;
  /**
   * Skip, in every pass, the objects and parts whose bounding spheres miss its frustum (the
   * view's, each reflection's narrowed to its mirror and cut by its plane, the light's). True by
   * default; turning it off changes no pixel, only the cost (a testing aid, as `scissor`).
   */
  culling: boolean;
  /**
   * Let small images of MeshObjects draw simplified levels of their geometry, within half a
   * pixel of the full surface (DETAIL_PIXEL_ERROR). True by default; off, every object draws its
   * full geometry (a testing aid, and what a page can set for exact geometry everywhere).
   */
  levelOfDetail: boolean;
  /**
   * Draw the MeshObjects that share one geometry and have equal materials (every field the same
   * value, whichever objects hold them) as one instanced draw per pass: 2,000 objects of 10
   * shapes in 32 colours cost a few hundred draws a pass instead of thousands. Only opaque and
   * alpha-masked ones with MeshObject's own draw, not mirrored by their scale. True by default;
   * turning it off changes no pixel, only the cost (a testing aid, as `culling`).
   */
  instancing: boolean;
  /**
   * Samples per pixel: 0 (the default) draws into the context's own framebuffer, with whatever
   * antialiasing the context was made with; 2, 4, 8… draw into a multisampled view target that
   * is resolved into the canvas at the end of the frame (clamped to the device's MAX_SAMPLES).
   * The context needs `alpha: true` for that resolve (the target is RGBA).
   */
  samples: number;
}

/** A renderer's settings before anything sets them: one bounce, stencil masking, shadows, culling, levels of detail and instancing on. */
export function defaultRendererSettings(): RendererSettings {
  return {
    masking: 'stencil',
    recursion: 1,
    shadows: true,
    shadowMapSize: DEFAULT_SHADOW_MAP_SIZE,
    clearColor: [0, 0, 0, 0],
    sky: false,
    groundProjection: noGroundProjection(),
    lighting: defaultLighting(),
    scissor: true,
    culling: true,
    levelOfDetail: true,
    instancing: true,
    samples: 0,
  };
}
