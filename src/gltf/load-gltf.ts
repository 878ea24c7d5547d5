import type { MeshObjectOptions } from '../scene/mesh-object-options.js';
import type { ImageDecoder } from './image-decoder.js';
import type { GLTFModel } from './gltf-model.js';
import type { GLTFSource } from './read-source.js';

export type { GLTFModel } from './gltf-model.js';
export type { GLTFSource } from './read-source.js';
export type { ImageDecoder } from './image-decoder.js';
export type { ModelPart } from './model-part.js';

/** What {@link loadGLTF} takes: limits, a signal, progress, and the model's placement. */
export interface LoadGLTFOptions extends Pick<MeshObjectOptions, 'position' | 'rotation' | 'scale' | 'castsShadow' | 'visible'> {
  /** Most bytes read, the file and every buffer and image it names together. Default 64 MiB. */
  readonly maxBytes?: number;
  /** Most vertices, all primitives together (a zero-filled accessor needs no bytes). Default 4,000,000. */
  readonly maxVertices?: number;
  /** Most triangles, all primitives together. Default 8,000,000. */
  readonly maxTriangles?: number;
  /**
   * Cancels the load (downloads, decoding, conversion): the promise rejects with
   * `signal.reason` (an `AbortError` DOMException unless `abort()` was given another).
   */
  readonly signal?: AbortSignal;
  /** Called with the fraction done, 0 to 1, never decreasing; 1 just before the promise resolves. */
  readonly progress?: (fraction: number) => void;
  /** Decodes the file's images (default: the browser's createImageBitmap, unpremultiplied). */
  readonly decodeImage?: ImageDecoder;
}

/**
 * Loads a glTF 2.0 model (.gltf with external or data: resources, or .glb) and makes a
 * {@link SceneObject} of its default scene: the node hierarchy and transforms, every triangle
 * primitive (indexed or not; lists, strips, fans; sparse, normalized, interleaved and quantized
 * accessors; Draco and meshopt compressed), its metallic-roughness materials with their
 * textures, and vertex colours. A .gltf's relative URIs resolve against its own URL.
 *
 * The parser (glTF-Transform) is a chunk of its own, fetched on the first call; the Draco and
 * meshopt decoders are fetched only for files that use them.
 *
 * @throws (rejects with) PlanarMirrorError naming the file (its URL, `"name.glb"` for a File,
 *   `blob`, `bytes`) and the problem: malformed JSON, a truncated GLB, a buffer or image that
 *   cannot be fetched, an accessor overrunning its buffer, an index naming no vertex, a
 *   non-finite position, an unsupported required extension, a limit exceeded; with
 *   `signal.reason` when `signal` aborts
 */
export async function loadGLTF(source: GLTFSource, options: LoadGLTFOptions = {}): Promise<GLTFModel> {
  const { readGLTFModel } = await import('./gltf-pipeline.js');
  return readGLTFModel(source, options);
}
