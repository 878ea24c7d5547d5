import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { MASKING_MODES, MAX_RECURSION, type MaskingMode, type RendererSettings } from '../render/renderer.js';
import { parseChoice, parseInteger, parseShadowMapSize, parseSwitch } from '../text/attribute-parsers.js';
import type { GLDevice } from '../gl/gl-device.js';
import { parseAntialias, samplesFor, type Antialias } from './antialias.js';
import type { AttributeBinding } from './attribute-element.js';
import { reportError } from './report-error.js';

/**
 * The rendering attributes (masking, recursion, disable-shadows, shadow-map-size, antialias), and the
 * migration of the old `shadows="off"` switch: it still turns shadows off, with a warning that
 * names its replacement.
 */
export class RenderOptions {
  masking: MaskingMode = 'stencil';
  recursion = 1;
  disableShadows = false;
  shadowMapSize = DEFAULT_SHADOW_MAP_SIZE;
  antialias: Antialias = 'auto';
  /** The old `shadows="off"` (or "false", …) is on the element. */
  private legacyShadowsOff = false;
  readonly bindings: ReadonlyMap<string, AttributeBinding>;

  constructor(private readonly host: HTMLElement) {
    this.bindings = new Map<string, AttributeBinding>([
      ['masking', { read: () => this.masking, apply: (text) => (this.masking = text === null ? 'stencil' : parseChoice(text, 'masking', MASKING_MODES)) }],
      ['recursion', { read: () => this.recursion, apply: (text) => this.setRecursion(text) }],
      ['disable-shadows', { read: () => this.disableShadows, apply: (text) => (this.disableShadows = text !== null) }],
      ['antialias', { read: () => (this.antialias === 0 ? 'off' : String(this.antialias)), apply: (text) => (this.antialias = parseAntialias(text)) }],
      ['shadow-map-size', { read: () => this.shadowMapSize, apply: (text) => (this.shadowMapSize = text === null ? DEFAULT_SHADOW_MAP_SIZE : parseShadowMapSize(text, 'shadow-map-size')) }],
    ]);
  }

  /** The removed `shadows` attribute: reported, and its "off" honoured until it is removed. */
  legacyShadows(text: string | null): void {
    if (text === null) {
      this.legacyShadowsOff = false;
      return;
    }
    const off = !parseSwitch(text, 'shadows');
    this.legacyShadowsOff = off;
    reportError(this.host, {
      type: 'attribute',
      attribute: 'shadows',
      value: text,
      message: off
        ? 'shadows="off" is replaced by the boolean attribute disable-shadows (shadows are off meanwhile)'
        : 'shadows is no longer an attribute: shadows are on unless disable-shadows is present',
    });
  }

  /** Into the renderer's settings, `antialias` as the device allows it (no allocation: frame loop). */
  applyTo(settings: RendererSettings, device: GLDevice): void {
    settings.samples = samplesFor(this.antialias, device.softwareRasterizer, device.maxSamples);
    settings.masking = this.masking;
    settings.recursion = this.recursion;
    settings.shadows = !this.disableShadows && !this.legacyShadowsOff;
    settings.shadowMapSize = this.shadowMapSize;
  }

  private setRecursion(text: string | null): void {
    const value = text === null ? 1 : parseInteger(text, 'recursion', 1, Number.MAX_SAFE_INTEGER);
    if (value > MAX_RECURSION) {
      reportError(this.host, {
        type: 'attribute',
        message: `recursion is clamped to ${MAX_RECURSION}: each level redraws the scene per visible mirror, and the stencil counts levels`,
        attribute: 'recursion',
        value: text ?? '',
      });
    }
    this.recursion = Math.min(value, MAX_RECURSION);
  }
}
