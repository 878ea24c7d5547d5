import { parsePlane } from '../math/plane.js';
import { parseSize } from '../math/size.js';
import { CLIPPING_MODES, type Mirror } from '../render/mirror.js';
import { parseChoice, parseDirection, parseNumberInRange, parseSwitch, parseVector3 } from './attribute-parsers.js';

/** The attributes that describe a mirror, on `<planar-mirror>` (its first mirror) and `<mirror-surface>`. */
export const MIRROR_ATTRIBUTES = ['plane', 'size', 'alpha', 'clipping', 'up', 'center', 'fresnel'] as const;
export type MirrorAttribute = (typeof MIRROR_ATTRIBUTES)[number];

/**
 * Defaults, as attribute text: the floor y = 0, 8 x 8, 40% opaque, oblique clipping; no up or
 * centre hint (null: world up, centred on the plane's point nearest the origin).
 */
export const MIRROR_DEFAULTS: Readonly<Record<MirrorAttribute, string | null>> = Object.freeze({
  plane: '0 1 0 0',
  size: '8 8',
  alpha: '0.4',
  clipping: 'oblique',
  up: null,
  center: null,
  fresnel: 'off',
});

export function isMirrorAttribute(name: string): name is MirrorAttribute {
  return (MIRROR_ATTRIBUTES as readonly string[]).includes(name);
}

/**
 * Parses one mirror attribute and applies it to `mirror`; `null` (attribute removed) restores the
 * default. Throws a PlanarMirrorError on a bad value, before changing anything.
 */
export function applyMirrorAttribute(mirror: Mirror, name: MirrorAttribute, text: string | null): void {
  const value = text ?? MIRROR_DEFAULTS[name];
  switch (name) {
    case 'plane':
      mirror.set({ plane: parsePlane(value ?? '') });
      return;
    case 'size':
      mirror.set({ size: parseSize(value ?? '') });
      return;
    case 'alpha':
      mirror.set({ alpha: parseNumberInRange(value ?? '', 'alpha', 0, 1) });
      return;
    case 'clipping':
      mirror.set({ clipping: parseChoice(value ?? '', 'clipping', CLIPPING_MODES) });
      return;
    case 'up':
      mirror.set({ up: value === null ? null : parseDirection(value, 'up') });
      return;
    case 'center':
      mirror.set({ center: value === null ? null : parseVector3(value, 'center') });
      return;
    case 'fresnel':
      mirror.set({ fresnel: parseSwitch(value ?? '', 'fresnel') });
      return;
  }
}
