import type { vec4 } from 'gl-matrix';
import { applyMirrorOptions, CLIPPING_MODES, MIRROR_SHAPES, type Mirror, type MirrorOptions } from '../render/mirror.js';
import { MIRROR_DEFAULTS, MIRROR_RANGES, resolveMirrorOptions } from '../render/mirror-options.js';
import type { AnyAttributeSpec, AttributeSpec } from './attribute-spec.js';
import { booleanType, choiceType, listType, numberType, pointsType, type ValueType } from './attribute-types.js';

// The attributes that describe a mirror: <planar-mirror>'s own first mirror and every
// <mirror-surface>'s. Each row gives its typed value to the Mirror, which checks it as it checks
// a script's options (render/mirror-options.ts: one set of rules, whichever way a value comes).

/**
 * A row whose value is the mirror option of the same name: set through the mirror's own checks
 * (null restores the option's default), read back by `read`.
 */
function mirrorRow<T>(name: keyof MirrorOptions & string, type: ValueType<T>, read: (mirror: Mirror) => unknown): AttributeSpec<Mirror, T> {
  return {
    name,
    property: name,
    group: 'mirror',
    type,
    default: (MIRROR_DEFAULTS as Record<string, unknown>)[name] as T | null,
    set: (mirror, value) => applyMirrorOptions(mirror, resolveMirrorOptions({ [name]: value })),
    get: read,
  };
}

const copy = (values: ArrayLike<number>): number[] => Array.from(values);

/** The plane's row: four numbers, normalised by the mirror (the property reads the unit normal). */
export const PLANE_TYPE = listType(4);

/** Every mirror attribute, in the order the docs list them. */
export const MIRROR_ATTRIBUTE_SPECS: readonly AnyAttributeSpec<Mirror>[] = Object.freeze([
  mirrorRow('plane', PLANE_TYPE, (m) => copy(m.plane as vec4)),
  mirrorRow('size', listType(2), (m) => copy(m.size)),
  mirrorRow('alpha', numberType(MIRROR_RANGES.alpha[0], MIRROR_RANGES.alpha[1]), (m) => m.alpha),
  mirrorRow('clipping', choiceType(CLIPPING_MODES), (m) => m.clipping),
  mirrorRow('up', listType(3), (m) => (m.hasUpHint ? copy(m.up) : null)),
  mirrorRow('center', listType(3), (m) => (m.hasCenter ? copy(m.center) : null)),
  mirrorRow('fresnel', booleanType, (m) => m.material.fresnel),
  mirrorRow('roughness', numberType(MIRROR_RANGES.roughness[0], MIRROR_RANGES.roughness[1]), (m) => m.roughness),
  mirrorRow('shape', choiceType(MIRROR_SHAPES), (m) => m.shape),
  mirrorRow('points', pointsType, (m) => m.points),
]);
