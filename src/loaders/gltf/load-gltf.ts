import type { MeshObjectOptions } from '../../scene/mesh-object-options.js';
import { TaskSlicer } from '../task-slicer.js';
import { EarlyRequest } from './early-request.js';
import type { ImageDecoder } from './image-decoder.js';
import type { GLTFModel } from './gltf-model.js';
import type { GLTFSource } from './read-source.js';

export type { GLTFModel, GLTFModelContents } from './gltf-model.js';
export type { GLTFSource } from './read-source.js';
export type { ImageDecoder } from './image-decoder.js';
export type { ModelPart } from './model-part.js';

/** The phase a {@link loadGLTF} is in, as its `progress` reports it. */
export type GLTFLoadPhase = 'fetch' | 'parse';

/** What `loadGLTF` takes: limits, a signal, progress, and the model's placement. */
export interface LoadGLTFOptions extends Pick<MeshObjectOptions, 'position' | 'rotation' | 'scale' | 'castsShadow' | 'visible'> {
  /**
   * Most bytes read, the file and every buffer and image it names together, and the arrays of
   * accessors without a bufferView (zero-filled: no bytes in the file, but memory all the same).
   * Default 64 MiB.
   */
  readonly maxBytes?: number;
  /** Most vertices drawn, all primitives together, each once per node that draws it. Default 4,000,000. */
  readonly maxVertices?: number;
  /** Most triangles drawn, counted as the vertices are. Default 8,000,000. */
  readonly maxTriangles?: number;
  /** Most nodes in the file. Default 50,000. */
  readonly maxNodes?: number;
  /** Deepest a node may be nested (a root is at depth 1). Default 1,000. */
  readonly maxNodeDepth?: number;
  /** Most draw parts: triangle primitives times the nodes that draw them (a draw call each, in every pass). Default 10,000. */
  readonly maxDrawParts?: number;
  /** Most texture pixels, every image the materials use counted once (each image at most 4096 on a side). Default 64 Mi (67,108,864). */
  readonly maxTexturePixels?: number;
  /**
   * Cancels the load (downloads, decoding, conversion): the promise rejects with
   * `signal.reason` (an `AbortError` DOMException unless `abort()` was given another).
   */
  readonly signal?: AbortSignal;
  /**
   * Called with the fraction done, 0 to 1, never decreasing (1 just before the promise resolves),
   * and the phase it is in: `fetch` while the file and its buffers and images arrive (to 0.7),
   * `parse` while they are decoded and the model is built.
   */
  readonly progress?: (fraction: number, phase: GLTFLoadPhase) => void;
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
 * The parser (glTF-Transform) is a chunk of its own, fetched on the first call; the file named
 * by a URL is requested at once, beside it, not after it has loaded. The Draco and meshopt
 * decoders are fetched only for files that use them.
 *
 * Every limit is over the whole model and checked from the JSON before any buffer is fetched or
 * allocated (the node tree in one linear walk; a scene that lists a node twice, or a node listed
 * twice as a child, is refused), and every image's size is read from its header before any is
 * decoded, so a hostile file is refused in milliseconds.
 *
 * @throws (rejects with) PlanarMirrorError naming the file (its URL, `"name.glb"` for a File,
 *   `blob`, `bytes`) and the problem: malformed JSON, a truncated GLB, a buffer or image that
 *   cannot be fetched, an accessor overrunning its buffer, an index naming no vertex, a
 *   non-finite position, an unsupported required extension, a limit exceeded (naming the limit's
 *   option and the part: node N, accessors[N], image N, mesh N primitive M); with
 *   `signal.reason` when `signal` aborts
 */
export async function loadGLTF(source: GLTFSource, options: LoadGLTFOptions = {}): Promise<GLTFModel> {
  const request = EarlyRequest.send(source, options.maxBytes, options.signal);
  // Made here, the slicer is in the entry: the parser chunk needs no chunk of its own after it
  // (it was bundle → parser → slicer chunk, one after the other).
  const slicer = new TaskSlicer(options.signal);
  try {
    const { readGLTFModel } = await import('./gltf-pipeline.js');
    return await readGLTFModel(source, options, request, slicer);
  } finally {
    request?.release();
  }
}
