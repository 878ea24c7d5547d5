import { srgbToLinear } from '../math/brdf.js';
import type { Renderer } from '../render/renderer.js';
import { defaultLighting, type LightingSettings } from '../scene/lighting.js';
import { parseDirection, parseNumberInRange } from '../text/attribute-parsers.js';
import type { AttributeBinding } from './attribute-element.js';
import { parseCSSColor } from './css-color.js';

/** The attributes of the scene's look: its background, its light and the exposure. */
export const LOOK_ATTRIBUTES = [
  'background',
  'exposure',
  'environment-intensity',
  'sun-intensity',
  'sun-color',
  'sun-direction',
  'shadow-intensity',
] as const;
export type LookAttribute = (typeof LOOK_ATTRIBUTES)[number];

export function isLookAttribute(name: string): name is LookAttribute {
  return (LOOK_ATTRIBUTES as readonly string[]).includes(name);
}

/**
 * The default background: transparent, so the page's own colour (light or dark) is the
 * scene's, and the element sits on any page without a box of another colour; a mirror's
 * surface blends over it with correct premultiplied alpha.
 */
export const DEFAULT_BACKGROUND = 'transparent';
/** The default direction towards the sun (the benchmark scene's light at (3, 8, 4)). */
export const DEFAULT_SUN_DIRECTION: readonly [number, number, number] = [3, 8, 4];

/** What the page chose for the scene's look, as the renderer takes it. */
export interface SceneLook {
  /** The canvas's clear colour: sRGB, premultiplied by its alpha ((0, 0, 0, 0) transparent). */
  readonly clearColor: [number, number, number, number];
  /** background="environment": the environment is drawn behind everything. */
  sky: boolean;
  readonly lighting: LightingSettings;
  /** Unit vector towards the sun. */
  readonly sunDirection: [number, number, number];
}

export function defaultLook(): SceneLook {
  const look: SceneLook = { clearColor: [0, 0, 0, 0], sky: false, lighting: defaultLighting(), sunDirection: [0, 0, 0] };
  setDirection(look.sunDirection, DEFAULT_SUN_DIRECTION);
  return look;
}

/**
 * Parses one look attribute into `look`; `null` (removed) restores its default.
 *
 * @throws PlanarMirrorError naming the attribute and the value, before changing anything
 */
export function applyLookAttribute(look: SceneLook, name: LookAttribute, text: string | null): void {
  const lighting = look.lighting;
  const defaults = defaultLighting();
  switch (name) {
    case 'background': {
      const word = text?.trim().toLowerCase();
      // The sky covers every pixel; under it, an opaque black.
      const value = text === null || word === 'transparent' ? [0, 0, 0, 0] : word === 'environment' ? [0, 0, 0, 1] : parseCSSColor(text, name);
      const a = value[3];
      look.clearColor.splice(0, 4, value[0] * a, value[1] * a, value[2] * a, a);
      look.sky = word === 'environment';
      return;
    }
    case 'exposure':
      lighting.exposure = text === null ? defaults.exposure : parseNumberInRange(text, name, 0, 100);
      return;
    case 'environment-intensity':
      lighting.environmentIntensity = text === null ? defaults.environmentIntensity : parseNumberInRange(text, name, 0, 100);
      return;
    case 'sun-intensity':
      lighting.sunIntensity = text === null ? defaults.sunIntensity : parseNumberInRange(text, name, 0, 1000);
      return;
    case 'shadow-intensity':
      lighting.shadowIntensity = text === null ? defaults.shadowIntensity : parseNumberInRange(text, name, 0, 1);
      return;
    case 'sun-color': {
      // A light has no alpha: a translucent colour's alpha is ignored.
      const [r, g, b] = text === null ? [1, 1, 1] : parseCSSColor(text, name);
      lighting.sunColor.splice(0, 3, srgbToLinear(r), srgbToLinear(g), srgbToLinear(b));
      return;
    }
    case 'sun-direction':
      setDirection(look.sunDirection, text === null ? DEFAULT_SUN_DIRECTION : parseDirection(text, name));
      return;
  }
}

function setDirection(out: [number, number, number], v: readonly number[]): void {
  const length = Math.hypot(v[0], v[1], v[2]);
  out[0] = v[0] / length;
  out[1] = v[1] / length;
  out[2] = v[2] / length;
}

/**
 * The bindings of the look attributes onto `look`: the colours read back as given (their text),
 * the numbers and the sun's direction as applied.
 */
export function lookBindings(look: SceneLook): Map<string, AttributeBinding> {
  const text: Partial<Record<LookAttribute, string | null>> = {};
  const read: Record<LookAttribute, () => unknown> = {
    background: () => text.background ?? DEFAULT_BACKGROUND,
    exposure: () => look.lighting.exposure,
    'environment-intensity': () => look.lighting.environmentIntensity,
    'sun-intensity': () => look.lighting.sunIntensity,
    'sun-color': () => text['sun-color'] ?? 'white',
    'sun-direction': () => [...look.sunDirection],
    'shadow-intensity': () => look.lighting.shadowIntensity,
  };
  const bindings = new Map<string, AttributeBinding>();
  for (const name of LOOK_ATTRIBUTES) {
    bindings.set(name, {
      read: read[name],
      apply: (value) => {
        applyLookAttribute(look, name, value);
        text[name] = value;
      },
    });
  }
  return bindings;
}

/** The element's background and light into the renderer (no allocation: frame loop). */
export function copyLook(renderer: Renderer, look: SceneLook): void {
  const settings = renderer.settings;
  const from = look.lighting;
  const to = settings.lighting;
  for (let i = 0; i < 4; i++) settings.clearColor[i] = look.clearColor[i];
  settings.sky = look.sky;
  for (let i = 0; i < 3; i++) to.sunColor[i] = from.sunColor[i];
  to.sunIntensity = from.sunIntensity;
  to.shadowIntensity = from.shadowIntensity;
  to.environmentIntensity = from.environmentIntensity;
  to.exposure = from.exposure;
  renderer.light.setDirection(look.sunDirection);
}
