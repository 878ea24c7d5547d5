import type { GLDevice } from '../gl/gl-device.js';
import type { MaskingMode, RendererSettings } from '../render/renderer.js';
import { samplesFor, type Antialias } from './antialias.js';
import { reportError } from './report-error.js';

/**
 * The rendering attributes (masking, recursion, disable-shadows, shadow-map-size, antialias), as
 * the attribute table gives them (their defaults are the table's), into the renderer's settings.
 */
export class RenderOptions {
  masking!: MaskingMode;
  recursion!: number;
  disableShadows!: boolean;
  shadowMapSize!: number;
  antialias!: Antialias;

  constructor(private readonly host: HTMLElement) {}

  /** Bounces: more than `most` is clamped, with a warning (each level redraws the scene per visible mirror). */
  setRecursion(value: number, most: number): void {
    if (value > most) {
      reportError(this.host, {
        type: 'attribute',
        message: `recursion is clamped to ${most}: each level redraws the scene per visible mirror, and the stencil counts levels`,
        attribute: 'recursion',
        value: String(value),
      });
    }
    this.recursion = Math.min(value, most);
  }

  /** Into the renderer's settings, `antialias` as the device allows it (no allocation: frame loop). */
  applyTo(settings: RendererSettings, device: GLDevice): void {
    settings.samples = samplesFor(this.antialias, device.softwareRasterizer, device.maxSamples);
    settings.masking = this.masking;
    settings.recursion = this.recursion;
    settings.shadows = !this.disableShadows;
    settings.shadowMapSize = this.shadowMapSize;
  }
}
