import { vec3, vec4, type mat4 } from 'gl-matrix';
import { boundingSphere } from '../geometry/bounding-sphere.js';
import { ModelTransform } from './model-transform.js';
import type { MeshData } from '../geometry/mesh-data.js';
import { parseColor, type ColorValue } from '../text/css-color.js';
import type { DrawContext } from './draw-context.js';
import type { AlphaMode, MeshMaterial } from './material.js';
import type { Texture } from './texture.js';
import { checkMeshObjectOptions, type MeshObjectOptions } from './mesh-object-options.js';
import { detailLevels, meshAtDetail, prepareDetailParts } from './detail-library.js';
import type { SceneObject } from './scene-object.js';

export type { MeshObjectOptions } from './mesh-object-options.js';

/**
 * Below this projected radius (drawing-buffer pixels) an object with a coarse geometry draws
 * it instead. The built-in teapot's coarse mesh has 4 segments per patch edge instead of 8:
 * its silhouette deviates from the full mesh's by r (1 - cos(pi / 16)) - r (1 - cos(pi / 32)),
 * under one pixel at r = 50. Deep reflections are small, and their cost is mostly vertices.
 */
export const COARSE_BELOW_PIXEL_RADIUS = 50;

/** The roughness of a built-in object unless its options say otherwise: a satin finish. */
export const DEFAULT_ROUGHNESS = 0.5;

export { MIN_SCALE } from './model-transform.js';
const worldCenter = vec3.create();

/**
 * A built-in object: triangles with a transform and a lit material. `position`, `rotation` and
 * `scale` are mutable vectors; after changing them, ask the element to render again
 * (`element.requestRender()`), unless it is animating anyway.
 */
export class MeshObject implements SceneObject {
  private readonly transform = new ModelTransform();
  /** World position. */
  readonly position: vec3 = this.transform.position;
  /** Euler angles in radians, applied X, then Y, then Z. */
  readonly rotation: vec3 = this.transform.rotation;
  /** Per axis; a zero is drawn as MIN_SCALE. */
  readonly scale: vec3 = this.transform.scale;
  visible = true;
  castsShadow = true;
  /**
   * Whether a small image of the object draws a simplified geometry, its surface within half a
   * pixel of the full one's (see MeshObjectOptions.levelOfDetail).
   */
  levelOfDetail = true;
  /** Colours are linear RGB (setColor converts sRGB); change the values in place. */
  readonly material: MeshMaterial & {
    color: vec3;
    emissive: vec3;
    opacity: number;
    metalness: number;
    roughness: number;
    map: Texture | null;
    metalnessRoughnessMap: Texture | null;
    normalMap: Texture | null;
    normalScale: number;
    occlusionMap: Texture | null;
    occlusionStrength: number;
    emissiveMap: Texture | null;
    emissiveIntensity: number;
    doubleSided: boolean;
    unlit: boolean;
    alphaMode: AlphaMode;
    alphaCutoff: number;
    clearcoat: number;
    clearcoatRoughness: number;
    sheenColor: vec3;
    sheenRoughness: number;
    ior: number;
    specular: number;
    specularColor: vec3;
    transmission: number;
    thickness: number;
    attenuationColor: vec3;
    attenuationDistance: number;
  };
  /** The local-space bounding sphere of the geometry (x, y, z, r). */
  protected readonly localBounds = vec4.create();

  /**
   * @param geometry the triangles
   * @param coarseGeometry an optional simpler version of the same shape, drawn in colour passes
   *   where the object's image is smaller than `COARSE_BELOW_PIXEL_RADIUS`
   */
  constructor(
    readonly geometry: MeshData,
    options: MeshObjectOptions = {},
    readonly coarseGeometry: MeshData | null = null,
  ) {
    options = checkMeshObjectOptions(options);
    if (options.position) vec3.copy(this.position, options.position as vec3);
    if (options.rotation) vec3.copy(this.rotation, options.rotation as vec3);
    if (options.scale) vec3.copy(this.scale, options.scale as vec3);
    this.material = {
      color: parseColor(options.color ?? '#c8a060', 'color'),
      opacity: options.opacity ?? 1,
      metalness: options.metalness ?? 0,
      roughness: options.roughness ?? DEFAULT_ROUGHNESS,
      emissive: parseColor(options.emissive ?? '#000000', 'emissive'),
      map: options.map ?? null,
      metalnessRoughnessMap: options.metalnessRoughnessMap ?? null,
      normalMap: options.normalMap ?? null,
      normalScale: options.normalScale ?? 1,
      occlusionMap: options.occlusionMap ?? null,
      occlusionStrength: options.occlusionStrength ?? 1,
      emissiveMap: options.emissiveMap ?? null,
      emissiveIntensity: options.emissiveIntensity ?? 1,
      doubleSided: options.doubleSided ?? false,
      unlit: options.unlit ?? false,
      alphaMode: options.alphaMode ?? ((options.opacity ?? 1) < 1 ? 'blend' : 'opaque'),
      alphaCutoff: options.alphaCutoff ?? 0.5,
      // The extensions' defaults leave the material on the plain shader (physical-features.ts).
      clearcoat: options.clearcoat ?? 0,
      clearcoatRoughness: options.clearcoatRoughness ?? 0,
      sheenColor: parseColor(options.sheenColor ?? '#000000', 'sheenColor'),
      sheenRoughness: options.sheenRoughness ?? 0,
      ior: options.ior ?? 1.5,
      specular: options.specular ?? 1,
      specularColor: parseColor(options.specularColor ?? '#ffffff', 'specularColor'),
      transmission: options.transmission ?? 0,
      thickness: options.thickness ?? 0,
      attenuationColor: parseColor(options.attenuationColor ?? '#ffffff', 'attenuationColor'),
      attenuationDistance: options.attenuationDistance ?? Infinity,
    };
    this.castsShadow = options.castsShadow ?? true;
    this.visible = options.visible ?? true;
    this.levelOfDetail = options.levelOfDetail ?? true;
    boundingSphere(this.localBounds, geometry.positions);
  }

  /** Sets the colour from '#rrggbb' or [r, g, b] (sRGB, 0..1). */
  setColor(color: ColorValue): void {
    parseColor(color, 'color', this.material.color);
  }

  /**
   * The world matrix from position, rotation and scale. Each pass asks for it (bounds and draw,
   * at every recursion level), so it is rebuilt only when one of the nine values changed.
   */
  modelMatrix(): mat4 {
    return this.transform.matrix();
  }

  getBoundingSphere(out: vec4): boolean {
    const model = this.modelMatrix();
    vec3.set(worldCenter, this.localBounds[0], this.localBounds[1], this.localBounds[2]);
    vec3.transformMat4(worldCenter, worldCenter, model);
    const s = this.scale;
    const maxScale = Math.max(Math.abs(s[0]), Math.abs(s[1]), Math.abs(s[2]));
    out[0] = worldCenter[0];
    out[1] = worldCenter[1];
    out[2] = worldCenter[2];
    out[3] = this.localBounds[3] * maxScale;
    return true;
  }

  /** Draws the geometry (a coarse or simplified one where it is small) with the public drawing API. */
  draw(context: DrawContext): void {
    context.drawMesh(this.geometryAt(context.pixelRadius, context.levelOfDetail), this.modelMatrix(), this.material);
  }

  /**
   * The geometry a pass draws for an image of `pixelRadius` (the object's projected radius in
   * drawing-buffer pixels; Infinity in the shadow pass, which always gets the full mesh): the
   * given coarse one where the image is small, else the coarsest simplified level within
   * detail-library's DETAIL_PIXEL_ERROR, else the full one.
   *
   * @param levelOfDetail false (the renderer's setting off) draws the full geometry
   */
  geometryAt(pixelRadius: number, levelOfDetail = true): MeshData {
    const coarse = this.coarseGeometry;
    if (coarse !== null) return pixelRadius < COARSE_BELOW_PIXEL_RADIUS ? coarse : this.geometry;
    if (!this.levelOfDetail || !levelOfDetail) return this.geometry;
    return meshAtDetail(this.geometry, pixelRadius, this.localBounds[3]);
  }
}

/**
 * Starts making the levels `object` will draw where it is small (`scene.add` calls it), so that
 * they are usually ready before its first small image. Only for a MeshObject that draws with
 * MeshObject's own `draw` (an InstancedMesh, a StaticBatch or a subclass with a draw of its own
 * never simplifies) and has no coarse geometry of its own.
 */
export function prepareDetailLevels(object: SceneObject): void {
  prepareDetailParts(object);
  if (!(object instanceof MeshObject) || object.draw !== MeshObject.prototype.draw) return;
  if (object.coarseGeometry === null && object.levelOfDetail) detailLevels(object.geometry);
}
