import { applyMirrorOptions, type ClippingMode, type Mirror, type MirrorShape } from '../render/mirror.js';
import { resolveMirrorOptions } from '../render/mirror-options.js';
import type { AttributeBinding } from './attribute-element.js';
import { MIRROR_ATTRIBUTE_SPECS } from './attribute-table.js';

/** The attributes that describe a mirror, on `<planar-mirror>` (its first mirror) and `<mirror-surface>`. */
export const MIRROR_ATTRIBUTES = MIRROR_ATTRIBUTE_SPECS.map((spec) => spec.name);

/**
 * Parses one mirror attribute and applies it to `mirror`; `null` (attribute removed) restores the
 * default. Throws a PlanarMirrorError on a bad value, before changing anything. The attribute
 * and the script options (`addMirror`, `Mirror.set`) share one validator.
 */
export function applyMirrorAttribute(mirror: Mirror, name: string, text: string | null): void {
  applyMirrorOptions(mirror, resolveMirrorOptions({ [name]: text }));
}

/** What reading each mirror attribute's property gives: copies, so the page cannot change the mirror behind its back. */
export function readMirrorAttribute(mirror: Mirror, name: string): unknown {
  switch (name) {
    case 'plane':
      return [mirror.plane[0], mirror.plane[1], mirror.plane[2], mirror.plane[3]];
    case 'size':
      return [mirror.size[0], mirror.size[1]];
    case 'alpha':
      return mirror.alpha;
    case 'clipping':
      return mirror.clipping;
    case 'up':
      return mirror.hasUpHint ? [mirror.up[0], mirror.up[1], mirror.up[2]] : null;
    case 'center':
      return mirror.hasCenter ? [mirror.center[0], mirror.center[1], mirror.center[2]] : null;
    case 'fresnel':
      return mirror.material.fresnel;
    case 'roughness':
      return mirror.roughness;
    case 'shape':
      return mirror.shape;
    case 'points':
      return mirror.points;
  }
  return undefined;
}

/** The bindings of every mirror attribute onto `mirror` (boolean text: '' on, null off). */
export function mirrorBindings(mirror: Mirror): Map<string, AttributeBinding> {
  const bindings = new Map<string, AttributeBinding>();
  for (const name of MIRROR_ATTRIBUTES) {
    bindings.set(name, {
      read: () => readMirrorAttribute(mirror, name),
      apply: (text) => applyMirrorAttribute(mirror, name, name === 'fresnel' ? (text === null ? null : 'on') : text),
    });
  }
  return bindings;
}

/**
 * The mirror attributes' properties, on `<planar-mirror>` (its first mirror) and
 * `<mirror-surface>`. Each takes its typed value or the attribute's text, read as the attribute
 * reads it; null or undefined restores the default; a bad value warns, fires `error` and is
 * ignored (nothing is thrown into the page).
 */
export interface MirrorAttributeProperties {
  /** The mirror's plane a, b, c, d (normal towards the reflecting side); `<planar-mirror>`'s reads null after `plane = 'none'`. */
  get plane(): [number, number, number, number] | null;
  set plane(value: readonly number[] | string | null | undefined);
  /** The mirror's width and height. */
  get size(): [number, number];
  set size(value: readonly number[] | string | null | undefined);
  /** Opacity of the mirror's surface over its reflection: 0 a perfect mirror, 1 opaque. */
  get alpha(): number;
  set alpha(value: number | null | undefined);
  /** How geometry behind the mirror is kept out of it: 'oblique', 'discard' or 'none'. */
  get clipping(): ClippingMode;
  set clipping(value: ClippingMode | null | undefined);
  /** The quad's up direction hint, or null for the default. */
  get up(): [number, number, number] | null;
  set up(value: readonly number[] | string | null | undefined);
  /** The point the quad is centred on (projected onto its plane), as given, or null for the plane's point nearest the origin. */
  get center(): [number, number, number] | null;
  set center(value: readonly number[] | string | null | undefined);
  /** Whether the opacity rises towards grazing angles. */
  get fresnel(): boolean;
  set fresnel(value: boolean | null | undefined);
  /** How rough the mirror is, 0..1: 0 a perfect mirror, more blurs the reflection (sharp at contact). */
  get roughness(): number;
  set roughness(value: number | null | undefined);
  /** The outline: 'rectangle' (its size), 'ellipse' (inscribed in it) or 'polygon' (its points). */
  get shape(): MirrorShape;
  set shape(value: MirrorShape | null | undefined);
  /** The polygon's corners `[x, y]` in the mirror's frame (right, up, from its centre), or null; takes `'x y, x y, …'`, pairs or a flat list. */
  get points(): [number, number][] | null;
  set points(value: readonly (readonly [number, number])[] | readonly number[] | string | null | undefined);
}
