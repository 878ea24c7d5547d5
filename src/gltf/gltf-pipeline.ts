import { Logger, WebIO } from '@gltf-transform/core';
import {
  EXTMeshoptCompression,
  KHRDracoMeshCompression,
  KHRMaterialsEmissiveStrength,
  KHRMaterialsUnlit,
  KHRMeshQuantization,
  KHRTextureTransform,
} from '@gltf-transform/extensions';
import type { Document } from '@gltf-transform/core';
import { vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { TaskSlicer } from '../loaders/task-slicer.js';
import { checkMeshObjectOptions } from '../scene/mesh-object-options.js';
import { ByteBudget } from './byte-budget.js';
import { readGLB, isGLB } from './glb-container.js';
import { checkBufferRanges, checkStructure } from './gltf-checks.js';
import { decodersFor } from './gltf-decoders.js';
import type { GLTFJSON } from './gltf-json.js';
import { MaterialConverter } from './gltf-materials.js';
import { GLTFModel } from './gltf-model.js';
import { gatherResources } from './gltf-resources.js';
import { documentToParts } from './gltf-scene.js';
import { decodeImageInBrowser } from './image-decoder.js';
import type { LoadGLTFOptions } from './load-gltf.js';
import { readSource, type GLTFSource } from './read-source.js';

// loadGLTF's working half, imported on its first use (load-gltf.ts): glTF-Transform and the
// conversion stay out of what every page loads.

export const GLTF_DEFAULT_MAX_BYTES = 64 * 1024 * 1024;
export const GLTF_DEFAULT_MAX_VERTICES = 4_000_000;
export const GLTF_DEFAULT_MAX_TRIANGLES = 8_000_000;

const EXTENSIONS = [
  KHRDracoMeshCompression,
  EXTMeshoptCompression,
  KHRMeshQuantization,
  KHRTextureTransform,
  KHRMaterialsUnlit,
  KHRMaterialsEmissiveStrength,
];

/** Reads, checks, decodes and converts a glTF source into a model (see loadGLTF). */
export async function readGLTFModel(source: GLTFSource, options: LoadGLTFOptions): Promise<GLTFModel> {
  const { signal } = options;
  signal?.throwIfAborted();
  const maxBytes = limit(options.maxBytes, 'maxBytes', GLTF_DEFAULT_MAX_BYTES);
  const maxVertices = limit(options.maxVertices, 'maxVertices', GLTF_DEFAULT_MAX_VERTICES);
  const maxTriangles = limit(options.maxTriangles, 'maxTriangles', GLTF_DEFAULT_MAX_TRIANGLES);
  const placement = checkMeshObjectOptions({
    position: options.position, rotation: options.rotation, scale: options.scale,
    castsShadow: options.castsShadow, visible: options.visible,
  });
  const progress = progressReporter(options.progress);
  const budget = new ByteBudget(maxBytes, signal);
  progress(0);
  const { bytes, name, base } = await readSource(source, budget, signal);
  progress(0.3);
  try {
    const { json, bin } = parseContainer(bytes, name);
    checkStructure(json, name);
    const { resources, buffers } = await gatherResources(json, bin, base, name, budget, signal, (done, total) => progress(0.3 + (0.4 * done) / total));
    checkBufferRanges(json, buffers, Math.max(maxVertices, maxTriangles * 3), name);
    const io = new WebIO()
      .setLogger(new Logger(Logger.Verbosity.ERROR))
      .registerExtensions(EXTENSIONS)
      .registerDependencies(await decodersFor(json));
    signal?.throwIfAborted();
    const document: Document = await io.readJSON({ json: json as never, resources: resources as Record<string, Uint8Array<ArrayBuffer>> });
    progress(0.8);
    signal?.throwIfAborted();
    const materials = new MaterialConverter(options.decodeImage ?? decodeImageInBrowser, name);
    const parts = await documentToParts(document, materials, { maxVertices, maxTriangles }, name, new TaskSlicer(signal));
    signal?.throwIfAborted();
    const model = new GLTFModel(parts);
    if (placement.position) vec3.copy(model.position, placement.position as vec3);
    if (placement.rotation) vec3.copy(model.rotation, placement.rotation as vec3);
    if (placement.scale) vec3.copy(model.scale, placement.scale as vec3);
    model.castsShadow = placement.castsShadow ?? true;
    model.visible = placement.visible ?? true;
    progress(1);
    return model;
  } catch (error) {
    signal?.throwIfAborted();
    if (error instanceof PlanarMirrorError) throw error;
    // The parser's and decoders' own errors: named after the file like ours.
    throw new PlanarMirrorError(`glTF ${name}: ${error instanceof Error ? error.message : String(error)}`);
  }
}

/** The JSON and BIN chunk of a .glb, or the JSON of a .gltf. */
function parseContainer(bytes: Uint8Array, name: string): { json: GLTFJSON; bin: Uint8Array | null } {
  const glb = isGLB(bytes) ? readGLB(bytes, name) : null;
  const text = new TextDecoder().decode(glb?.json ?? bytes);
  let json: GLTFJSON;
  try {
    json = JSON.parse(text) as GLTFJSON;
  } catch (error) {
    throw new PlanarMirrorError(`glTF ${name} is not valid JSON (${error instanceof Error ? error.message : String(error)})`);
  }
  return { json, bin: glb?.bin ?? null };
}

function limit(value: number | undefined, option: string, fallback: number): number {
  if (value === undefined) return fallback;
  if (!Number.isInteger(value) || value < 1) {
    throw new PlanarMirrorError(`loadGLTF: options.${option} must be a whole number of 1 or more, got ${JSON.stringify(value) ?? String(value)}`);
  }
  return value;
}

/** Calls `callback` with a fraction only when it grew, so a listener never sees it go back. */
function progressReporter(callback: ((fraction: number) => void) | undefined): (fraction: number) => void {
  let last = -1;
  return (fraction) => {
    if (callback === undefined || fraction <= last) return;
    last = fraction;
    callback(fraction);
  };
}
