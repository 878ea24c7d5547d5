import { mat4, vec3, vec4 } from 'gl-matrix';
import type { Bounds } from '../../geometry/mesh-data.js';
import type { DrawContext } from '../../scene/draw-context.js';
import type { SceneObject } from '../../scene/scene-object.js';
import { boundsOfParts } from './model-bounds.js';
import type { ModelPart } from './model-part.js';
import { ModelTransform } from '../../scene/model-transform.js';

const center = vec3.create();

/**
 * A loaded glTF scene (`loadGLTF`): its node hierarchy flattened into parts, one per
 * primitive under each node, each drawn with the node's matrix under the model's own
 * `position`, `rotation` and `scale` (mutable vectors, as on the built-in shapes; after changing
 * them, `element.requestRender()`). The parts' world matrices are rebuilt only when the model
 * moves, so drawing allocates nothing.
 */
export class GLTFModel implements SceneObject {
  visible = true;
  castsShadow = true;
  /** The primitives under their nodes, in the file's scene order. */
  readonly parts: readonly ModelPart[];
  /** The bounds of every part in the model's own space (before position, rotation, scale). */
  readonly localBounds: Bounds;
  private readonly transform = new ModelTransform();
  /** Where the model's origin stands in the world. */
  readonly position: vec3 = this.transform.position;
  /** Radians about X, Y, Z (applied as MeshObject applies them). */
  readonly rotation: vec3 = this.transform.rotation;
  /** Per axis; a zero is drawn as 1e-6. */
  readonly scale: vec3 = this.transform.scale;
  private readonly localSphere = vec4.create();
  private builtVersion = -1;

  constructor(parts: readonly ModelPart[]) {
    this.parts = parts;
    this.localBounds = boundsOfParts(parts);
    const { min, max } = this.localBounds;
    vec4.set(
      this.localSphere,
      (min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2,
      Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2,
    );
  }

  /** The model's matrix from position, rotation and scale (cached). */
  modelMatrix(): mat4 {
    return this.transform.matrix();
  }

  /** The world-space bounds of every vertex under its node and the model's transform (for framing). */
  worldBounds(): Bounds {
    return boundsOfParts(this.parts, this.modelMatrix());
  }

  getBoundingSphere(out: vec4): boolean {
    const model = this.modelMatrix();
    vec3.set(center, this.localSphere[0], this.localSphere[1], this.localSphere[2]);
    vec3.transformMat4(center, center, model);
    const s = this.transform.scale;
    out[0] = center[0];
    out[1] = center[1];
    out[2] = center[2];
    out[3] = this.localSphere[3] * Math.max(Math.abs(s[0]), Math.abs(s[1]), Math.abs(s[2]));
    return true;
  }

  draw(context: DrawContext): void {
    const model = this.modelMatrix();
    const parts = this.parts;
    if (this.builtVersion !== this.transform.version) {
      for (let i = 0; i < parts.length; i++) mat4.multiply(parts[i].world, model, parts[i].matrix);
      this.builtVersion = this.transform.version;
    }
    for (let i = 0; i < parts.length; i++) context.drawMesh(parts[i].mesh, parts[i].world, parts[i].material);
  }
}
