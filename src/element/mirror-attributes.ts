import { applyMirrorOptions, type Mirror } from '../render/mirror.js';
import { resolveMirrorOptions } from '../render/mirror-options.js';

/** The attributes that describe a mirror, on `<planar-mirror>` (its first mirror) and `<mirror-surface>`. */
export const MIRROR_ATTRIBUTES = ['plane', 'size', 'alpha', 'clipping', 'up', 'center', 'fresnel', 'shape', 'points'] as const;
export type MirrorAttribute = (typeof MIRROR_ATTRIBUTES)[number];

export function isMirrorAttribute(name: string): name is MirrorAttribute {
  return (MIRROR_ATTRIBUTES as readonly string[]).includes(name);
}

/**
 * Parses one mirror attribute and applies it to `mirror`; `null` (attribute removed) restores the
 * default. Throws a PlanarMirrorError on a bad value, before changing anything. The attribute
 * and the script options (`addMirror`, `Mirror.set`) share one validator.
 */
export function applyMirrorAttribute(mirror: Mirror, name: MirrorAttribute, text: string | null): void {
  applyMirrorOptions(mirror, resolveMirrorOptions({ [name]: text }));
}
