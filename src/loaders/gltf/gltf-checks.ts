import { PlanarMirrorError } from '../../errors.js';
import { clipText } from '../../text/quote-text.js';
import { COMPONENT_BYTES, TYPE_COMPONENTS, type GLTFAccessorJSON, type GLTFJSON } from './gltf-json.js';

/** The extensions a file may require: the parser reads them and the renderer draws them. */
export const SUPPORTED_EXTENSIONS: readonly string[] = [
  'KHR_draco_mesh_compression',
  'EXT_meshopt_compression',
  'EXT_mesh_gpu_instancing',
  'KHR_mesh_quantization',
  'KHR_texture_transform',
  'KHR_materials_unlit',
  'KHR_materials_emissive_strength',
  'KHR_materials_clearcoat',
  'KHR_materials_sheen',
  'KHR_materials_ior',
  'KHR_materials_specular',
  'KHR_materials_transmission',
  'KHR_materials_volume',
  'KHR_texture_basisu',
  'EXT_texture_webp',
  'EXT_texture_avif',
  'KHR_materials_variants',
  'KHR_lights_punctual',
];

/**
 * The extensions a file uses (extensionsUsed) that are not read, in its order (anisotropy,
 * iridescence, dispersion, ...): the model is drawn without them, and says so once.
 */
export function unreadExtensions(json: GLTFJSON): string[] {
  const used = Array.isArray(json.extensionsUsed) ? (json.extensionsUsed as unknown[]) : [];
  return [...new Set(used.map(String))].filter((name) => !SUPPORTED_EXTENSIONS.includes(name));
}

/** Throws a PlanarMirrorError with a problem of the file (the checks' way to refuse). */
export type Fail = (problem: string) => never;

/** A {@link Fail} whose errors name the file: `glTF "model.glb": <problem>`. */
export function failer(name: string): Fail {
  return (problem) => {
    throw new PlanarMirrorError(`glTF ${name}: ${problem}`);
  };
}

/** A JSON value as a message shows it: cut to 200 characters (a 1 MB string is not repeated). */
export const jsonText = (value: unknown): string => clipText(JSON.stringify(value) ?? String(value));

const isObject = (value: unknown): boolean => value !== null && typeof value === 'object' && !Array.isArray(value);
const isIndex = (value: unknown, length: number): boolean => Number.isInteger(value) && (value as number) >= 0 && (value as number) < length;

/**
 * Checks a document's structure before anything is fetched or parsed: glTF 2.0, only supported
 * required extensions, every index naming something that exists, byte strides glTF allows, so
 * the parser cannot read past an array (the node tree is gltf-hierarchy.ts's to check).
 *
 * @throws PlanarMirrorError naming `name` and the first problem found
 */
export function checkStructure(json: GLTFJSON, name: string): void {
  const fail = failer(name);
  if (json === null || typeof json !== 'object' || Array.isArray(json)) fail('the JSON is not a glTF object');
  const version = json.asset?.version;
  if (typeof version !== 'string' || !version.startsWith('2.')) fail(`asset.version is ${jsonText(version)}: only glTF 2.x is read`);
  for (const key of ['scenes', 'nodes', 'meshes', 'skins', 'materials', 'textures', 'images', 'samplers', 'accessors', 'bufferViews', 'buffers']) {
    if (json[key] === undefined) continue;
    if (!Array.isArray(json[key])) fail(`${key} is not an array`);
    const list = json[key] as unknown[];
    for (let i = 0; i < list.length; i++) if (!isObject(list[i])) fail(`${key}[${i}] is not an object`);
  }
  const required = json.extensionsRequired ?? [];
  if (!Array.isArray(required)) fail('extensionsRequired is not an array');
  for (const extension of required as unknown[]) {
    if (!SUPPORTED_EXTENSIONS.includes(String(extension))) {
      fail(`requires the extension ${jsonText(extension)}, which is not supported (supported: ${SUPPORTED_EXTENSIONS.join(', ')})`);
    }
  }
  const count = (key: string): number => (json[key] as unknown[] | undefined)?.length ?? 0;
  const ref = (value: unknown, key: string, where: string): void => {
    if (value !== undefined && !isIndex(value, count(key))) fail(`${where} names ${key} ${jsonText(value)}, which does not exist (there are ${count(key)})`);
  };
  ref(json.scene, 'scenes', 'scene');
  (json.scenes ?? []).forEach((scene, s) => listOf(scene.nodes, `scenes[${s}].nodes`, fail).forEach((n) => ref(n, 'nodes', `scenes[${s}]`)));
  (json.nodes ?? []).forEach((node, n) => {
    ref(node.mesh, 'meshes', `nodes[${n}]`);
    ref(node.skin, 'skins', `nodes[${n}]`);
    for (const child of listOf(node.children, `nodes[${n}].children`, fail)) ref(child, 'nodes', `nodes[${n}].children`);
  });
  (json.meshes ?? []).forEach((mesh, m) => {
    listOf(mesh.primitives, `meshes[${m}].primitives`, fail).forEach((value, p) => {
      const primitive = value as NonNullable<typeof mesh.primitives>[number];
      const where = `meshes[${m}].primitives[${p}]`;
      if (!isObject(primitive)) fail(`${where} is not an object`);
      for (const [semantic, accessor] of Object.entries(primitive.attributes ?? {})) ref(accessor, 'accessors', `${where}.${semantic}`);
      ref(primitive.indices, 'accessors', `${where}.indices`);
      ref(primitive.material, 'materials', `${where}.material`);
      listOf(primitive.targets, `${where}.targets`, fail).forEach((target, t) => {
        if (!isObject(target)) fail(`${where}.targets[${t}] is not an object`);
        for (const [semantic, accessor] of Object.entries(target as Record<string, unknown>)) ref(accessor, 'accessors', `${where}.targets[${t}].${semantic}`);
      });
    });
  });
  (json.skins ?? []).forEach((skin, s) => {
    const joints = listOf(skin.joints, `skins[${s}].joints`, fail);
    if (joints.length === 0) fail(`skins[${s}] has no joints`);
    joints.forEach((joint) => ref(joint, 'nodes', `skins[${s}].joints`));
    ref(skin.inverseBindMatrices, 'accessors', `skins[${s}].inverseBindMatrices`);
    ref(skin.skeleton, 'nodes', `skins[${s}].skeleton`);
  });
  (json.materials ?? []).forEach((material, m) => {
    const pbr = (material.pbrMetallicRoughness ?? {}) as Record<string, { index?: unknown } | undefined>;
    for (const info of [pbr.baseColorTexture, pbr.metallicRoughnessTexture, material.normalTexture, material.occlusionTexture, material.emissiveTexture]) {
      if (info !== undefined) ref((info as { index?: unknown }).index, 'textures', `materials[${m}]`);
    }
    // The extensions' texture references too (glTF-Transform would otherwise fail on them unnamed).
    const extensions = (material as { extensions?: unknown }).extensions;
    if (isObject(extensions)) {
      for (const [extension, value] of Object.entries(extensions as Record<string, unknown>)) {
        if (!isObject(value)) continue;
        for (const [key, info] of Object.entries(value as Record<string, unknown>)) {
          if (key.endsWith('Texture') && isObject(info)) ref((info as { index?: unknown }).index, 'textures', `materials[${m}].extensions.${extension}.${key}`);
        }
      }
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
    const stride = view.byteStride;
    if (stride !== undefined && !(Number.isInteger(stride) && (stride as number) >= 4 && (stride as number) <= 252 && (stride as number) % 4 === 0)) {
      fail(`bufferViews[${v}].byteStride is ${jsonText(stride)}: glTF allows a multiple of 4 from 4 to 252`);
    }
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
 * Runs on the declared lengths, before any buffer is fetched or decoded (a 40 MB data: URI that
 * its accessors overrun is refused unread); the bytes that arrive are then held to those lengths.
 *
 * @param bufferLengths each buffer's byteLength when it has data (a URI, or the GLB's BIN chunk), null when none
 * @throws PlanarMirrorError naming `name`, the accessor or view, and the sizes
 */
export function checkBufferRanges(json: GLTFJSON, bufferLengths: readonly (number | null)[], maxElements: number, name: string): void {
  const fail = failer(name);
  const viewLengths = (json.bufferViews ?? []).map((view, v) => {
    const meshopt = view.extensions?.EXT_meshopt_compression;
    const byteLength = nonNegative(view.byteLength, `bufferViews[${v}].byteLength`, fail);
    if (meshopt !== undefined) {
      const source = bufferLengths[meshopt.buffer as number];
      const end = nonNegative(meshopt.byteOffset ?? 0, `bufferViews[${v}] meshopt byteOffset`, fail) + nonNegative(meshopt.byteLength, `bufferViews[${v}] meshopt byteLength`, fail);
      if (source === null || source === undefined) fail(`bufferViews[${v}]'s meshopt data names buffer ${meshopt.buffer}, which has no data`);
      if (end > source!) fail(`bufferViews[${v}]'s meshopt data ends at byte ${end}, past the end of buffer ${meshopt.buffer} (${source} bytes)`);
      const decoded = nonNegative(meshopt.count, `bufferViews[${v}] meshopt count`, fail);
      if (decoded > maxElements) fail(`bufferViews[${v}] decodes to ${decoded} elements, over the limit of ${maxElements}`);
      if (decoded * nonNegative(meshopt.byteStride, `bufferViews[${v}] meshopt byteStride`, fail) !== byteLength) {
        fail(`bufferViews[${v}]: meshopt count x byteStride is not its byteLength (${byteLength})`);
      }
      return byteLength;
    }
    const buffer = bufferLengths[view.buffer as number];
    if (buffer === null || buffer === undefined) fail(`bufferViews[${v}] names buffer ${view.buffer}, which has no data`);
    const end = nonNegative(view.byteOffset ?? 0, `bufferViews[${v}].byteOffset`, fail) + byteLength;
    if (end > buffer!) fail(`bufferViews[${v}] ends at byte ${end}, past the end of buffer ${view.buffer} (${buffer} bytes)`);
    return byteLength;
  });
  (json.accessors ?? []).forEach((accessor, a) => checkAccessor(json, accessor, a, viewLengths, maxElements, fail));
}

function checkAccessor(json: GLTFJSON, accessor: GLTFAccessorJSON, a: number, viewLengths: number[], maxElements: number, fail: Fail): void {
  const where = `accessors[${a}]`;
  const componentBytes = COMPONENT_BYTES[accessor.componentType as number];
  const components = TYPE_COMPONENTS[accessor.type as string];
  if (componentBytes === undefined) fail(`${where}.componentType ${jsonText(accessor.componentType)} is not a glTF component type`);
  if (components === undefined) fail(`${where}.type ${jsonText(accessor.type)} is not a glTF accessor type`);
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

/**
 * Each buffer's declared byteLength when it has data (a URI, or for buffer 0 without one the
 * GLB's BIN chunk), null when it has none (a meshopt fallback buffer).
 *
 * @throws PlanarMirrorError naming `name` and the buffer when a byteLength is not a whole number
 */
export function declaredBufferLengths(json: GLTFJSON, hasBin: boolean, name: string): (number | null)[] {
  const fail = failer(name);
  return (json.buffers ?? []).map((buffer, b) => {
    const length = nonNegative(buffer.byteLength, `buffers[${b}].byteLength`, fail);
    return typeof buffer.uri === 'string' || (b === 0 && hasBin) ? length : null;
  });
}

function nonNegative(value: unknown, where: string, fail: Fail): number {
  if (!Number.isInteger(value) || (value as number) < 0) fail(`${where} is ${jsonText(value)}, not a whole number of 0 or more`);
  return value as number;
}
