import { COMPONENT_BYTES, TYPE_COMPONENTS, type GLTFJSON } from './gltf-json.js';

/** What a whole model may draw: {@link checkTotals}'s limits. */
export interface DrawLimits {
  readonly maxVertices: number;
  readonly maxTriangles: number;
  readonly maxDrawParts: number;
}

/** What a model draws, counted from its JSON. */
export interface ModelTotals {
  /** Triangle primitives drawn, each once per node that instances its mesh (a draw call each, per pass). */
  readonly drawParts: number;
  /** Vertices of the triangle primitives, over every instance. */
  readonly vertices: number;
  /** Triangles, over every instance. */
  readonly triangles: number;
}

const TRIANGLES = 4;
const TRIANGLE_STRIP = 5;
const TRIANGLE_FAN = 6;

/**
 * Counts what the drawn nodes draw, from the accessors' counts alone (nothing is read or
 * decoded, so an accessor without a bufferView counts like any other), and checks the totals
 * against the limits: every primitive of a mesh once per node that instances it, its vertices
 * and triangles likewise. Linear in the nodes plus the primitives: each mesh is summed once.
 *
 * @param drawn the nodes drawn, each once (checkHierarchy)
 * @param fail throws a PlanarMirrorError with the problem (the caller names the file)
 */
export function checkTotals(json: GLTFJSON, drawn: Int32Array, limits: DrawLimits, fail: (problem: string) => never): ModelTotals {
  const meshes = json.meshes ?? [];
  const perMesh = meshes.map((mesh) => meshTotals(json, mesh.primitives ?? []));
  let drawParts = 0;
  let vertices = 0;
  let triangles = 0;
  for (let i = 0; i < drawn.length; i++) {
    const mesh = json.nodes![drawn[i]].mesh;
    if (typeof mesh !== 'number') continue;
    const totals = perMesh[mesh];
    drawParts += totals.drawParts;
    vertices += totals.vertices;
    triangles += totals.triangles;
  }
  const instances = `${drawParts} draw parts (primitives times the nodes that draw them)`;
  if (drawParts > limits.maxDrawParts) fail(`it draws ${instances}, over the limit of ${limits.maxDrawParts} (maxDrawParts)`);
  if (vertices > limits.maxVertices) fail(`it draws ${vertices} vertices in its ${instances}, over the limit of ${limits.maxVertices} (maxVertices)`);
  if (triangles > limits.maxTriangles) fail(`it draws ${triangles} triangles in its ${instances}, over the limit of ${limits.maxTriangles} (maxTriangles)`);
  return { drawParts, vertices, triangles };
}

function meshTotals(json: GLTFJSON, primitives: NonNullable<NonNullable<GLTFJSON['meshes']>[number]['primitives']>): ModelTotals {
  let drawParts = 0;
  let vertices = 0;
  let triangles = 0;
  for (const primitive of primitives) {
    const mode = (primitive as { mode?: unknown }).mode ?? TRIANGLES;
    // Points and lines are not drawn.
    if (mode !== TRIANGLES && mode !== TRIANGLE_STRIP && mode !== TRIANGLE_FAN) continue;
    drawParts++;
    const positions = countOf(json, primitive.attributes?.POSITION);
    const indices = primitive.indices === undefined ? positions : countOf(json, primitive.indices);
    vertices += positions;
    triangles += mode === TRIANGLES ? Math.floor(indices / 3) : Math.max(indices - 2, 0);
  }
  return { drawParts, vertices, triangles };
}

function countOf(json: GLTFJSON, accessor: unknown): number {
  if (typeof accessor !== 'number') return 0;
  const count = json.accessors![accessor].count;
  return typeof count === 'number' && count > 0 ? count : 0;
}

/**
 * The bytes the parser allocates for accessors that have no bufferView (zero-filled, or sparse
 * over zeros): they need no bytes in the file, but their arrays do, so a 300-byte file can ask
 * for a gigabyte. Draco's accessors are left out: their data comes from the decoder, whose input
 * is in the file.
 */
export function zeroFilledBytes(json: GLTFJSON): number {
  const accessors = json.accessors ?? [];
  const decoded = new Set<unknown>();
  for (const mesh of json.meshes ?? []) {
    for (const primitive of mesh.primitives ?? []) {
      if ((primitive as { extensions?: Record<string, unknown> }).extensions?.KHR_draco_mesh_compression === undefined) continue;
      decoded.add(primitive.indices);
      for (const accessor of Object.values(primitive.attributes ?? {})) decoded.add(accessor);
    }
  }
  let bytes = 0;
  for (let a = 0; a < accessors.length; a++) {
    const accessor = accessors[a];
    if (accessor.bufferView !== undefined || decoded.has(a)) continue;
    const count = typeof accessor.count === 'number' ? accessor.count : 0;
    bytes += count * (COMPONENT_BYTES[accessor.componentType as number] ?? 0) * (TYPE_COMPONENTS[accessor.type as string] ?? 0);
  }
  return bytes;
}
