/** The parts of a glTF JSON document that are checked before the parser sees it (glTF 2.0 schema). */
export interface GLTFJSON {
  asset?: { version?: unknown };
  extensionsUsed?: unknown;
  extensionsRequired?: unknown;
  scene?: unknown;
  scenes?: { nodes?: unknown }[];
  nodes?: { children?: unknown; mesh?: unknown; skin?: unknown }[];
  meshes?: { primitives?: { attributes?: Record<string, unknown>; indices?: unknown; material?: unknown; targets?: unknown }[] }[];
  skins?: { joints?: unknown; inverseBindMatrices?: unknown; skeleton?: unknown }[];
  /** Checked apart (gltf-animations.ts): a bad animation is left out, not the model refused. */
  animations?: unknown;
  materials?: Record<string, unknown>[];
  textures?: { source?: unknown; sampler?: unknown }[];
  images?: { uri?: unknown; bufferView?: unknown; mimeType?: unknown }[];
  samplers?: unknown[];
  accessors?: GLTFAccessorJSON[];
  bufferViews?: GLTFBufferViewJSON[];
  buffers?: { uri?: unknown; byteLength?: unknown }[];
  [key: string]: unknown;
}

export interface GLTFAccessorJSON {
  bufferView?: unknown;
  byteOffset?: unknown;
  componentType?: unknown;
  normalized?: unknown;
  count?: unknown;
  type?: unknown;
  sparse?: {
    count?: unknown;
    indices?: { bufferView?: unknown; byteOffset?: unknown; componentType?: unknown };
    values?: { bufferView?: unknown; byteOffset?: unknown };
  };
}

export interface GLTFBufferViewJSON {
  buffer?: unknown;
  byteOffset?: unknown;
  byteLength?: unknown;
  byteStride?: unknown;
  extensions?: { EXT_meshopt_compression?: { buffer?: unknown; byteOffset?: unknown; byteLength?: unknown; byteStride?: unknown; count?: unknown } };
}

/** Bytes per component of each glTF componentType. */
export const COMPONENT_BYTES: Readonly<Record<number, number>> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
/** Components per element of each glTF accessor type. */
export const TYPE_COMPONENTS: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
