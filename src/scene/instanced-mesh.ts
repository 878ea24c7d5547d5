import { vec4 } from 'gl-matrix';
import { transformSphere } from '../geometry/bounding-sphere.js';
import type { MeshData } from '../geometry/mesh-data.js';
import type { DrawContext } from './draw-context.js';
import { MeshInstances } from './mesh-instances.js';
import { MeshObject, type MeshObjectOptions } from './mesh-object.js';

/**
 * Thousands of copies of one mesh in one material, drawn in one call per pass (the view, every
 * reflection, the shadow map) and culled as a group. `matrices` holds 16 numbers a copy
 * (column-major), each placing a copy in the object's space; the object's own `position`,
 * `rotation` and `scale` move them all. After changing the matrices call {@link InstancedMesh.matricesChanged}
 * (and `element.requestRender()` unless the element animates anyway).
 *
 * ```ts
 * const matrices = new Float32Array(16 * 10_000);
 * // ...fill with mat4.fromTranslation(...) per copy...
 * element.scene.add(new InstancedMesh(Box({ size: 0.2 }).geometry, matrices, { color: '#c08040' }));
 * ```
 */
export class InstancedMesh extends MeshObject {
  /** The copies' matrices and their bounds. */
  readonly instances: MeshInstances;

  /**
   * @throws PlanarMirrorError when `matrices` is not a Float32Array of 16 finite numbers a copy
   */
  constructor(geometry: MeshData, matrices: Float32Array, options: MeshObjectOptions = {}) {
    super(geometry, options);
    this.instances = new MeshInstances(matrices);
    this.instances.updateBounds(this.localBounds);
  }

  /** How many copies are drawn. */
  get count(): number {
    return this.instances.count;
  }

  /** After changing {@link InstancedMesh.instances}' matrices: uploads them again on the next frame and refits the bounds. */
  matricesChanged(): void {
    this.instances.version++;
    this.instances.updateBounds(this.localBounds);
  }

  /** Counts changes of the matrices (the shadow map is kept while it and the transform stay). */
  drawVersion(): number {
    return this.instances.version;
  }

  /** A sphere around every copy, under the object's transform. */
  override getBoundingSphere(out: vec4): boolean {
    transformSphere(out, this.instances.bounds, this.modelMatrix());
    return true;
  }

  override draw(context: DrawContext): void {
    context.drawMesh(this.geometry, this.modelMatrix(), this.material, null, this.instances);
  }
}
