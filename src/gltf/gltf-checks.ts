import { PlanarMirrorError } from '../errors.js';
import { COMPONENT_BYTES, TYPE_COMPONENTS, type GLTFAccessorJSON, type GLTFJSON } from './gltf-json.js';

/** The extensions a file may require: the parser reads them and the renderer draws them. */
export const SUPPORTED_EXTENSIONS: readonly string[] = [
  'KHR_draco_mesh_compression',
  'EXT_meshopt_compression',
  'KHR_mesh_quantization',
  'KHR_texture_transform',
  'KHR_materials_unlit',
  'KHR_materials_emissive_strength',
];

type Fail = (problem: string) => never;

function failer(name: string): Fail {
  return (problem) => {
    throw new PlanarMirrorError(`glTF ${name}: ${problem}`);
  };
}

const isIndex = (value: unknown, length: number): boolean => Number.isInteger(value) && (value as number) >= 0 && (value as number) < length;

/**
 * Checks a document's structure before anything is fetched or parsed: glTF 2.0, only supported
 * required extensions, every index naming something that exists, and nodes forming trees (one
 * parent each, no cycles), so neither the parser nor the walk over the hierarchy can loop or
 * read past an array.
 *
 * @throws PlanarMirrorError naming `name` and the first problem found
 */
export function checkStructure(json: GLTFJSON, name: string): void {
  const fail = failer(name);
  if (json === null || typeof json !== 'object' || Array.isArray(json)) fail('the JSON is not a glTF object');
  const version = json.asset?.version;
  if (typeof version !== 'string' || !version.startsWith('2.')) fail(`asset.version is ${JSON.stringify(version)}: only glTF 2.x is read`);
  for (const key of ['scenes', 'nodes', 'meshes', 'materials', 'textures', 'images', 'samplers', 'accessors', 'bufferViews', 'buffers']) {
    if (json[key] !== undefined && !Array.isArray(json[key])) fail(`${key} is not an array`);
  }
  const required = json.extensionsRequired ?? [];
  if (!Array.isArray(required)) fail('extensionsRequired is not an array');
  for (const extension of required as unknown[]) {
    if (!SUPPORTED_EXTENSIONS.includes(String(extension))) {
      fail(`requires the extension ${JSON.stringify(extension)}, which is not supported (supported: ${SUPPORTED_EXTENSIONS.join(', ')})`);
    }
  }
  const count = (key: string): number => (json[key] as unknown[] | undefined)?.length ?? 0;
  const ref = (value: unknown, key: string, where: string): void => {
    if (value !== undefined && !isIndex(value, count(key))) fail(`${where} names ${key} ${JSON.stringify(value)}, which does not exist (there are ${count(key)})`);
  };
  ref(json.scene, 'scenes', 'scene');
  (json.scenes ?? []).forEach((scene, s) => listOf(scene.nodes, `scenes[${s}].nodes`, fail).forEach((n) => ref(n, 'nodes', `scenes[${s}]`)));
  const parents = new Array<number>(count('nodes')).fill(-1);
  (json.nodes ?? []).forEach((node, n) => {
    ref(node.mesh, 'meshes', `nodes[${n}]`);
    for (const child of listOf(node.children, `nodes[${n}].children`, fail)) {
      ref(child, 'nodes', `nodes[${n}]`);
      const c = child as number;
      if (parents[c] !== -1 || c === n) fail(`node ${c} has two parents (nodes ${parents[c]} and ${n}): nodes must form trees`);
      parents[c] = n;
    }
  });
  for (let n = 0; n < parents.length; n++) {
    // One parent each: following parents either ends or comes back round (a cycle).
    for (let p = parents[n], steps = 0; p !== -1; p = parents[p]) {
      if (++steps > parents.length) fail(`node ${n} is its own ancestor: nodes must form trees`);
    }
  }
  (json.meshes ?? []).forEach((mesh, m) => {
    listOf(mesh.primitives, `meshes[${m}].primitives`, fail).forEach((value, p) => {
      const primitive = value as NonNullable<typeof mesh.primitives>[number];
      const where = `meshes[${m}].primitives[${p}]`;
      for (const [semantic, accessor] of Object.entries(primitive.attributes ?? {})) ref(accessor, 'accessors', `${where}.${semantic}`);
      ref(primitive.indices, 'accessors', `${where}.indices`);
      ref(primitive.material, 'materials', `${where}.material`);
    });
  });
  (json.materials ?? []).forEach((material, m) => {
    const pbr = (material.pbrMetallicRoughness ?? {}) as Record<string, { index?: unknown } | undefined>;
    for (const info of [pbr.baseColorTexture, pbr.metallicRoughnessTexture, material.normalTexture, material.occlusionTexture, material.emissiveTexture]) {
      if (info !== undefined) ref((info as { index?: unknown }).index, 'textures', `materials[${m}]`);
    }
  });
  (json.textures ?? []).forEach((texture, t) => {
    ref(texture.source, 'images', `textures[${t}]`);
    ref(texture.sampler, 'samplers', `textures[${t}]`);
  });
  (json.images ?? []).forEach((image, i) => {
    ref(image.bufferView, 'bufferViews', `images[${i}]`);
    if (image.uri === undefined && image.bufferView === undefined) fail(`images[${i}] has neither a uri nor a bufferView`);
  });
  (json.accessors ?? []).forEach((accessor, a) => {
    ref(accessor.bufferView, 'bufferViews', `accessors[${a}]`);
    ref(accessor.sparse?.indices?.bufferView, 'bufferViews', `accessors[${a}].sparse.indices`);
    ref(accessor.sparse?.values?.bufferView, 'bufferViews', `accessors[${a}].sparse.values`);
  });
  (json.bufferViews ?? []).forEach((view, v) => {
    ref(view.buffer, 'buffers', `bufferViews[${v}]`);
    ref(view.extensions?.EXT_meshopt_compression?.buffer, 'buffers', `bufferViews[${v}].EXT_meshopt_compression`);
  });
}

function listOf(value: unknown, where: string, fail: Fail): unknown[] {
  if (value === undefined) return [];
  if (!Array.isArray(value)) fail(`${where} is not an array`);
  return value as unknown[];
}

/**
 * Checks that every bufferView lies inside its buffer's bytes and every accessor inside its
 * bufferView (the last element ends within it, at its stride), that element counts stay under
 * `maxElements` (a zero-filled or sparse accessor needs no bytes in the file, but its array
 * does) and meshopt's decoded views too: no accessor reads past the data the file brought.
 *
 * @param buffers each buffer's bytes as fetched, decoded or taken from the GLB (null: none)
 * @throws PlanarMirrorError naming `name`, the accessor or view, and the sizes
 */
export function checkBufferRanges(json: GLTFJSON, buffers: readonly (Uint8Array | null)[], maxElements: number, name: string): void {
  const fail = failer(name);
  const viewLengths = (json.bufferViews ?? []).map((view, v) => {
    const meshopt = view.extensions?.EXT_meshopt_compression;
    const byteLength = nonNegative(view.byteLength, `bufferViews[${v}].byteLength`, fail);
    if (meshopt !== undefined) {
      const source = buffers[meshopt.buffer as number];
      const end = nonNegative(meshopt.byteOffset ?? 0, `bufferViews[${v}] meshopt byteOffset`, fail) + nonNegative(meshopt.byteLength, `bufferViews[${v}] meshopt byteLength`, fail);
      if (source === null || source === undefined) fail(`bufferViews[${v}]'s meshopt data names buffer ${meshopt.buffer}, which has no data`);
      if (end > source!.byteLength) fail(`bufferViews[${v}]'s meshopt data ends at byte ${end}, past the end of buffer ${meshopt.buffer} (${source!.byteLength} bytes)`);
      const decoded = nonNegative(meshopt.count, `bufferViews[${v}] meshopt count`, fail);
      if (decoded > maxElements) fail(`bufferViews[${v}] decodes to ${decoded} elements, over the limit of ${maxElements}`);
      if (decoded * nonNegative(meshopt.byteStride, `bufferViews[${v}] meshopt byteStride`, fail) !== byteLength) {
        fail(`bufferViews[${v}]: meshopt count x byteStride is not its byteLength (${byteLength})`);
      }
      return byteLength;
    }
    const buffer = buffers[view.buffer as number];
    if (buffer === null || buffer === undefined) fail(`bufferViews[${v}] names buffer ${view.buffer}, which has no data`);
    const end = nonNegative(view.byteOffset ?? 0, `bufferViews[${v}].byteOffset`, fail) + byteLength;
    if (end > buffer!.byteLength) fail(`bufferViews[${v}] ends at byte ${end}, past the end of buffer ${view.buffer} (${buffer!.byteLength} bytes)`);
    return byteLength;
  });
  (json.accessors ?? []).forEach((accessor, a) => checkAccessor(json, accessor, a, viewLengths, maxElements, fail));
}

function checkAccessor(json: GLTFJSON, accessor: GLTFAccessorJSON, a: number, viewLengths: number[], maxElements: number, fail: Fail): void {
  const where = `accessors[${a}]`;
  const componentBytes = COMPONENT_BYTES[accessor.componentType as number];
  const components = TYPE_COMPONENTS[accessor.type as string];
  if (componentBytes === undefined) fail(`${where}.componentType ${JSON.stringify(accessor.componentType)} is not a glTF component type`);
  if (components === undefined) fail(`${where}.type ${JSON.stringify(accessor.type)} is not a glTF accessor type`);
  const count = nonNegative(accessor.count, `${where}.count`, fail);
  if (count > maxElements) fail(`${where} has ${count} elements, over the limit of ${maxElements}`);
  const range = (view: unknown, byteOffset: unknown, elements: number, elementBytes: number, part: string): void => {
    if (view === undefined || elements === 0) return;
    const stride = (json.bufferViews![view as number].byteStride as number | undefined) ?? elementBytes;
    const end = nonNegative(byteOffset ?? 0, `${part}.byteOffset`, fail) + (elements - 1) * stride + elementBytes;
    const length = viewLengths[view as number];
    if (end > length) {
      fail(`${part} overruns its buffer: ${elements} elements of ${elementBytes} bytes (stride ${stride}) end at byte ${end} of bufferView ${view}, which has ${length}`);
    }
  };
  range(accessor.bufferView, accessor.byteOffset, count, componentBytes * components, where);
  const sparse = accessor.sparse;
  if (sparse !== undefined) {
    const sparseCount = nonNegative(sparse.count, `${where}.sparse.count`, fail);
    if (sparseCount > count) fail(`${where}.sparse.count ${sparseCount} is more than the accessor's ${count} elements`);
    const indexBytes = COMPONENT_BYTES[sparse.indices?.componentType as number];
    if (indexBytes === undefined) fail(`${where}.sparse.indices.componentType is not a glTF component type`);
    range(sparse.indices?.bufferView, sparse.indices?.byteOffset, sparseCount, indexBytes, `${where}.sparse.indices`);
    range(sparse.values?.bufferView, sparse.values?.byteOffset, sparseCount, componentBytes * components, `${where}.sparse.values`);
  }
}

function nonNegative(value: unknown, where: string, fail: Fail): number {
  if (!Number.isInteger(value) || (value as number) < 0) fail(`${where} is ${JSON.stringify(value)}, not a whole number of 0 or more`);
  return value as number;
}
