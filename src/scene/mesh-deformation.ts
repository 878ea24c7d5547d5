/**
 * How a skinned or morphed mesh is posed this frame, for {@link DrawContext.drawMesh}: its
 * joint matrices (16 numbers a joint, column-major, in the space the draw's model matrix takes
 * them from) and its morph target weights. One per drawn instance (a glTF model keeps one per
 * part); the GPU copy is made on first use and refreshed when {@link MeshDeformation.version} moved, once per
 * frame however many passes draw it.
 */
export class MeshDeformation {
  /** Bump after changing the matrices or the weights. */
  version = 0;

  constructor(
    /** Null: the mesh is not skinned. */
    readonly jointMatrices: Float32Array | null,
    /** Null: the mesh has no morph targets. */
    readonly morphWeights: Float32Array | null,
  ) {}
}
