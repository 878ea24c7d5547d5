import { parseColor, type ColorValue } from '../text/css-color.js';
import { PlanarMirrorError } from '../errors.js';
import { describe } from '../geometry/validate.js';
import { ALPHA_MODES, type AlphaMode } from './material.js';
import { Texture } from './texture.js';

/** Options shared by every built-in object. */
export interface MeshObjectOptions {
  /** World position. Default (0, 0, 0). */
  position?: readonly [number, number, number];
  /** Euler angles in radians, applied X, then Y, then Z. Default (0, 0, 0). */
  rotation?: readonly [number, number, number];
  /** Per-axis scale, each non-zero (hide an object with `visible = false`). Default (1, 1, 1). */
  scale?: readonly [number, number, number];
  /** Base colour: a CSS colour ('#c8a060', 'rgb(…)', 'rebeccapurple') or [r, g, b] in 0..1 (sRGB). Default '#c8a060'. */
  color?: ColorValue;
  /** 0 a dielectric (plastic, paint, wood) .. 1 a metal. Default 0. */
  metalness?: number;
  /** 0 polished (sharp reflections) .. 1 matte. Default 0.5 (the teapot: 0.35). */
  roughness?: number;
  /** The base colour texture (from {@link loadTexture}), times `color`; needs texture coordinates. */
  map?: Texture | null;
  /** Metalness (B) and roughness (G) texture, linear (`colorSpace: 'linear'`), times the factors. */
  metalnessRoughnessMap?: Texture | null;
  /** Tangent-space normal map, linear (`colorSpace: 'linear'`); tangents are derived from the uvs. */
  normalMap?: Texture | null;
  /** Strength of the normal map's bumps (its x and y scale). Default 1. */
  normalScale?: number;
  /** Ambient occlusion texture (R), linear; darkens the environment's light. */
  occlusionMap?: Texture | null;
  /** 0..1. Default 1. */
  occlusionStrength?: number;
  /** Light given off, same forms as `color`. Default '#000000' (none). */
  emissive?: ColorValue;
  /** Emissive texture (sRGB), times `emissive`. */
  emissiveMap?: Texture | null;
  /** Multiplies `emissive`, 0 or more (above 1 for glowing, tone-mapped highlights). Default 1. */
  emissiveIntensity?: number;
  /** Draw the back faces too (thin sheets, open shapes). Default false: back faces are culled. */
  doubleSided?: boolean;
  /** The base colour as it is, no light or shadow (labels, backdrops). Default false. */
  unlit?: boolean;
  /** Opacity 0..1. Default 1. Below 1 the object is blended unless `alphaMode` says otherwise. */
  opacity?: number;
  /** 'opaque', 'mask' (cut out below `alphaCutoff`) or 'blend'. Default 'blend' if `opacity` is below 1, else 'opaque'. */
  alphaMode?: AlphaMode;
  /** The cutoff of 'mask', 0..1. Default 0.5. */
  alphaCutoff?: number;
  /** A clear lacquer over the material (car paint, varnished wood), 0..1. Default 0: none. */
  clearcoat?: number;
  /** The lacquer's roughness, 0..1. Default 0. */
  clearcoatRoughness?: number;
  /** A fabric's sheen at grazing angles (velvet), same forms as `color`. Default '#000000': none. */
  sheenColor?: ColorValue;
  /** The sheen's roughness, 0..1. Default 0. */
  sheenRoughness?: number;
  /** Index of refraction, 1 to 10 (sets the dielectric reflectance; 1 removes it). Default 1.5. */
  ior?: number;
  /** The dielectric reflection's strength, 0..1. Default 1. */
  specular?: number;
  /** Tints the dielectric reflection, same forms as `color`. Default '#ffffff'. */
  specularColor?: ColorValue;
  /** Light passing through (glass), 0..1; refracts what is drawn behind the object. Default 0. */
  transmission?: number;
  /** The glass's thickness in the object's units, 0 (a thin wall) or more. Default 0. */
  thickness?: number;
  /** The colour white light turns after `attenuationDistance` in the glass, same forms as `color`. Default '#ffffff'. */
  attenuationColor?: ColorValue;
  /** The distance for `attenuationColor`, more than 0 (Infinity: no absorption). Default Infinity. */
  attenuationDistance?: number;
  castsShadow?: boolean;
  visible?: boolean;
  /**
   * Where the object's image is small, draw a simplified version of its geometry whose surface
   * lies within half a pixel of the full one's (made once per geometry, off the frame). Default
   * true; false always draws the full geometry. Geometries under 128 triangles, skinned or
   * morphed ones, and objects given a coarse geometry of their own (the teapot) never simplify.
   */
  levelOfDetail?: boolean;
}

/**
 * Checks the options of a built-in object before it is made. Each field is refused (not
 * clamped: a wrong number is a bug to see, not to hide) with a PlanarMirrorError naming it and
 * its value: position and rotation must be three finite numbers (float32 range), scale three
 * finite non-zero numbers (a zero flattens the object and leaves its normals undefined),
 * opacity, metalness, roughness, occlusionStrength, clearcoat, clearcoatRoughness,
 * sheenRoughness, specular and transmission numbers from 0 to 1, emissiveIntensity and
 * thickness 0 or more, ior from 1 to 10, attenuationDistance above 0 (Infinity allowed), normalScale finite, the maps Textures, castsShadow, visible, levelOfDetail, doubleSided and
 * unlit booleans; colours any CSS colour or [r, g, b] in 0..1 (text/css-color.ts).
 */
export function checkMeshObjectOptions(options: unknown): MeshObjectOptions {
  if (options === undefined) return {};
  if (typeof options !== 'object' || options === null) {
    throw new PlanarMirrorError(`object options must be an object such as { position: [0, 1, 0] }, got ${describe(options)}`);
  }
  const o = options as Record<string, unknown>;
  if (o.position !== undefined) checkVector('position', o.position, false);
  if (o.rotation !== undefined) checkVector('rotation', o.rotation, false);
  if (o.scale !== undefined) checkVector('scale', o.scale, true);
  if (o.opacity !== undefined) checkNumber('opacity', o.opacity, 0, 1);
  if (o.metalness !== undefined) checkNumber('metalness', o.metalness, 0, 1);
  if (o.alphaCutoff !== undefined) checkNumber('alphaCutoff', o.alphaCutoff, 0, 1);
  if (o.alphaMode !== undefined && !ALPHA_MODES.includes(o.alphaMode as AlphaMode)) {
    throw new PlanarMirrorError(`alphaMode must be one of ${ALPHA_MODES.map((m) => `'${m}'`).join(', ')}, got ${describe(o.alphaMode)}`);
  }
  for (const name of ['map', 'metalnessRoughnessMap', 'normalMap', 'occlusionMap', 'emissiveMap'] as const) {
    const value = o[name];
    if (value !== undefined && value !== null && !(value instanceof Texture)) {
      throw new PlanarMirrorError(`${name} must be a Texture (from loadTexture), got ${describe(value)}`);
    }
  }
  if (o.normalScale !== undefined && (typeof o.normalScale !== 'number' || !Number.isFinite(o.normalScale))) {
    throw new PlanarMirrorError(`normalScale must be a finite number, got ${describe(o.normalScale)}`);
  }
  if (o.occlusionStrength !== undefined) checkNumber('occlusionStrength', o.occlusionStrength, 0, 1);
  if (o.emissiveIntensity !== undefined) checkNumber('emissiveIntensity', o.emissiveIntensity, 0, Number.MAX_VALUE);
  if (o.roughness !== undefined) checkNumber('roughness', o.roughness, 0, 1);
  for (const name of ['clearcoat', 'clearcoatRoughness', 'sheenRoughness', 'specular', 'transmission'] as const) {
    if (o[name] !== undefined) checkNumber(name, o[name], 0, 1);
  }
  if (o.ior !== undefined) checkNumber('ior', o.ior, 1, 10);
  if (o.thickness !== undefined) checkNumber('thickness', o.thickness, 0, Number.MAX_VALUE);
  if (o.attenuationDistance !== undefined && !(typeof o.attenuationDistance === 'number' && o.attenuationDistance > 0)) {
    throw new PlanarMirrorError(`attenuationDistance must be a number above 0 (Infinity: no absorption), got ${describe(o.attenuationDistance)}`);
  }
  // Checked here too, so an object is never half made: the colour's own parser says what is wrong.
  for (const name of ['color', 'emissive', 'sheenColor', 'specularColor', 'attenuationColor'] as const) if (o[name] !== undefined) parseColor(o[name] as ColorValue, name);
  for (const name of ['castsShadow', 'visible', 'levelOfDetail', 'doubleSided', 'unlit'] as const) {
    if (o[name] !== undefined && typeof o[name] !== 'boolean') {
      throw new PlanarMirrorError(`${name} must be true or false, got ${describe(o[name])}`);
    }
  }
  return o as MeshObjectOptions;
}

function checkVector(name: string, value: unknown, nonZero: boolean): void {
  const length = typeof value === 'object' && value !== null ? (value as { length?: unknown }).length : undefined;
  if (length !== 3) throw new PlanarMirrorError(`${name} must be three numbers [x, y, z], got ${describe(value)}`);
  for (let i = 0; i < 3; i++) {
    const v = (value as ArrayLike<unknown>)[i];
    if (typeof v !== 'number' || !Number.isFinite(Math.fround(v))) {
      throw new PlanarMirrorError(`${name}[${i}] is ${describe(v)}: each of x, y, z must be a finite number`);
    }
    if (nonZero && Math.fround(v) === 0) {
      throw new PlanarMirrorError(`${name}[${i}] is ${v}: a scale must not be zero (use visible = false to hide an object)`);
    }
  }
}

function checkNumber(name: string, value: unknown, min: number, max: number): void {
  if (typeof value !== 'number' || !(value >= min && value <= max)) {
    throw new PlanarMirrorError(`${name} must be a number from ${min} to ${max}, got ${describe(value)}`);
  }
}
