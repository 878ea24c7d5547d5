import { Logger, WebIO } from '@gltf-transform/core';
import {
  EXTMeshGPUInstancing,
  EXTMeshoptCompression,
  EXTTextureAVIF,
  EXTTextureWebP,
  KHRDracoMeshCompression,
  KHRMaterialsEmissiveStrength,
  KHRLightsPunctual,
  KHRMaterialsUnlit,
  KHRMaterialsVariants,
  KHRMeshQuantization,
  KHRTextureBasisu,
  KHRTextureTransform,
} from '@gltf-transform/extensions';
import type { Document } from '@gltf-transform/core';
import { vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../../errors.js';
import { installExtensionCode } from '../../install-extension-code.js';
import { decodeUTF8Sliced } from '../sliced-decoding.js';
import { TaskSlicer } from '../task-slicer.js';
import { checkMeshObjectOptions } from '../../scene/mesh-object-options.js';
import { ByteBudget } from './byte-budget.js';
import { readGLB, isGLB } from './glb-container.js';
import { checkBufferRanges, checkStructure, declaredBufferLengths, failer, SUPPORTED_EXTENSIONS, unreadExtensions } from './gltf-checks.js';
import { checkHierarchy } from './gltf-hierarchy.js';
import { checkImages, imageFallbacks } from './gltf-images.js';
import { modelLimits } from './gltf-limits.js';
import { checkTotals, zeroFilledBytes } from './gltf-totals.js';
import { decodersFor } from './gltf-decoders.js';
import type { GLTFJSON } from './gltf-json.js';
import { MaterialConverter } from './gltf-materials.js';
import { PHYSICAL_EXTENSIONS } from './gltf-physical.js';
import { GLTFModel } from './gltf-model.js';
import { gatherResources } from './gltf-resources.js';
import { documentToModel } from './gltf-scene.js';
import { variantNames } from './gltf-variants.js';
import { readLights } from './gltf-lights.js';
import { dropUnreadableAnimations, readAnimations } from './gltf-animations.js';
import { motionBounds } from './motion-bounds.js';
import { PoseBounds } from './pose-bounds.js';
import { decodeImageInBrowser } from './image-decoder.js';
import type { EarlyRequest } from './early-request.js';
import type { GLTFLoadPhase, LoadGLTFOptions } from './load-gltf.js';
import { readSource, type GLTFSource } from './read-source.js';

// loadGLTF's working half, imported on its first use (load-gltf.ts): glTF-Transform and the
// conversion stay out of what every page loads.

const EXTENSIONS = [
  KHRDracoMeshCompression,
  EXTMeshoptCompression,
  EXTMeshGPUInstancing,
  KHRMeshQuantization,
  KHRTextureTransform,
  KHRMaterialsUnlit,
  KHRMaterialsEmissiveStrength,
  ...PHYSICAL_EXTENSIONS,
  KHRTextureBasisu,
  EXTTextureWebP,
  EXTTextureAVIF,
  KHRMaterialsVariants,
  KHRLightsPunctual,
];

/**
 * Reads, checks, decodes and converts a glTF source into a model (see loadGLTF); `request`: the
 * source's, sent already; `slicer`: the load's (its clock, its signal).
 */
export async function readGLTFModel(
  source: GLTFSource,
  options: LoadGLTFOptions,
  request: EarlyRequest | null = null,
  slicer = new TaskSlicer(options.signal),
): Promise<GLTFModel> {
  const { signal } = options;
  signal?.throwIfAborted();
  // The lights' shading and the KTX2 upload, which came in this chunk, for the GL side.
  installExtensionCode();
  const limits = modelLimits(options);
  const placement = checkMeshObjectOptions({
    position: options.position, rotation: options.rotation, scale: options.scale,
    castsShadow: options.castsShadow, visible: options.visible,
  });
  const progress = progressReporter(options.progress);
  const budget = new ByteBudget(limits.maxBytes, signal);
  progress(0, 'fetch');
  const { bytes, name, base } = await readSource(source, budget, signal, request);
  progress(0.3, 'fetch');
  let materials: MaterialConverter | null = null;
  try {
    const { json, bin } = await parseContainer(bytes, name, slicer);
    // Everything the JSON alone can tell is checked before a buffer is fetched or allocated.
    const fail = failer(name);
    checkStructure(json, name);
    const keptAnimations = dropUnreadableAnimations(json);
    const { drawn } = checkHierarchy(json, limits, fail);
    checkTotals(json, drawn, limits, fail);
    budget.take(zeroFilledBytes(json), `glTF ${name}: zero-filling its accessors without a bufferView (their arrays count as if in the file)`);
    checkBufferRanges(json, declaredBufferLengths(json, bin !== null, name), Math.max(limits.maxVertices, limits.maxTriangles * 3), name);
    const { resources, buffers } = await gatherResources(json, bin, base, name, budget, signal, (done, total) => progress(0.3 + (0.4 * done) / total, 'fetch'));
    progress(0.7, 'parse');
    // An image over the limits is refused here, from its header, and never decoded; the model draws without it.
    const refusedImages = checkImages(json, (image) => imageBytes(json, image, resources, buffers), limits.maxTexturePixels, `glTF ${name}`, fail);
    // Before the parser reads it: its image extensions replace each texture's source with theirs.
    const fallbackImages = imageFallbacks(json);
    const io = new WebIO()
      .setLogger(new Logger(Logger.Verbosity.ERROR))
      .registerExtensions(EXTENSIONS)
      .registerDependencies(await decodersFor(json));
    signal?.throwIfAborted();
    const document: Document = await io.readJSON({ json: json as never, resources: resources as Record<string, Uint8Array<ArrayBuffer>> });
    progress(0.8, 'parse');
    signal?.throwIfAborted();
    const fileTextures = document.getRoot().listTextures();
    const fallbacks = new Map([...fallbackImages].map(([image, fallback]) => [fileTextures[image], fileTextures[fallback]]));
    const refused = new Map([...refusedImages].map(([image, why]) => [fileTextures[image], why]));
    materials = new MaterialConverter(options.decodeImage ?? decodeImageInBrowser, name, fileTextures, fallbacks, refused);
    const root = document.getRoot();
    const structure = await documentToModel(document, materials, limits, name, slicer);
    const problems = [...keptAnimations.problems.map((problem) => `glTF ${name}: ${problem}`), ...materials.problems, ...structure.problems];
    const unread = unreadExtensions(json);
    if (unread.length > 0) problems.push(`glTF ${name}: uses ${unread.join(', ')}, which ${unread.length === 1 ? 'is' : 'are'} not read: drawn without ${unread.length === 1 ? 'it' : 'them'} (read: ${SUPPORTED_EXTENSIONS.join(', ')})`);
    const animationProblems: string[] = [];
    const animations = readAnimations(root.listAnimations(), keptAnimations, root.listNodes(), structure.nodeIndex, structure.nodes, animationProblems);
    problems.push(...animationProblems.map((problem) => `glTF ${name}: ${problem}`));
    const poses = new PoseBounds(structure.parts, structure.skins);
    const localBounds = poses.measure(structure.nodes);
    const bounds = await motionBounds(poses, structure.nodes, animations, slicer);
    signal?.throwIfAborted();
    const lightProblems: string[] = [];
    const lights = readLights(root.listNodes(), structure.nodeIndex, lightProblems);
    problems.push(...lightProblems.map((problem) => `glTF ${name}: ${problem}`));
    const model = new GLTFModel({ ...structure, animations, localBounds, motionBounds: bounds, problems, variants: variantNames(document), lights });
    if (placement.position) vec3.copy(model.position, placement.position as vec3);
    if (placement.rotation) vec3.copy(model.rotation, placement.rotation as vec3);
    if (placement.scale) vec3.copy(model.scale, placement.scale as vec3);
    model.castsShadow = placement.castsShadow ?? true;
    model.visible = placement.visible ?? true;
    progress(1, 'parse');
    return model;
  } catch (error) {
    // Nothing decoded for a refused model outlives it: its bitmaps are closed now, not at the next GC.
    materials?.dispose();
    signal?.throwIfAborted();
    if (error instanceof PlanarMirrorError) throw error;
    // The parser's and decoders' own errors: named after the file like ours.
    throw new PlanarMirrorError(`glTF ${name}: ${error instanceof Error ? error.message : String(error)}`);
  }
}

/** Characters of JSON over which its parse gets a task of its own. */
const LONG_TEXT = 1 << 20;

/** The JSON and BIN chunk of a .glb, or the JSON of a .gltf (its text decoded in slices: it may hold a 40 MB data: URI). */
async function parseContainer(bytes: Uint8Array, name: string, slicer: TaskSlicer): Promise<{ json: GLTFJSON; bin: Uint8Array | null }> {
  const glb = isGLB(bytes) ? readGLB(bytes, name) : null;
  const text = await decodeUTF8Sliced(glb?.json ?? bytes, slicer);
  // JSON.parse cannot be cut: a long text starts a task of its own (about 100 ms for 40 MB here).
  if (text.length > LONG_TEXT) await slicer.yield();
  let json: GLTFJSON;
  try {
    json = JSON.parse(text) as GLTFJSON;
  } catch (error) {
    throw new PlanarMirrorError(`glTF ${name} is not valid JSON (${error instanceof Error ? error.message : String(error)})`);
  }
  return { json, bin: glb?.bin ?? null };
}

/** Image `i`'s bytes: its URI's (fetched or data:), or its bufferView's; null when it has none. */
function imageBytes(json: GLTFJSON, i: number, resources: Record<string, Uint8Array>, buffers: readonly (Uint8Array | null)[]): Uint8Array | null {
  const image = json.images![i];
  if (typeof image.uri === 'string') return resources[image.uri] ?? null;
  const view = json.bufferViews![image.bufferView as number];
  const buffer = buffers[view.buffer as number];
  if (buffer === null || buffer === undefined) return null;
  const start = (view.byteOffset as number | undefined) ?? 0;
  return buffer.subarray(start, start + (view.byteLength as number));
}

/**
 * Calls `callback` only when the fraction grew or the phase changed, so a listener never sees
 * the fraction go back, nor the same report twice.
 */
function progressReporter(callback: LoadGLTFOptions['progress']): (fraction: number, phase: GLTFLoadPhase) => void {
  let last = -1;
  let lastPhase: GLTFLoadPhase | null = null;
  return (fraction, phase) => {
    if (callback === undefined || fraction < last || (fraction === last && phase === lastPhase)) return;
    last = fraction;
    lastPhase = phase;
    callback(fraction, phase);
  };
}
