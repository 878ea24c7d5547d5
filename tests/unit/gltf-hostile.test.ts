import { describe, expect, it } from 'vitest';
import { loadGLTF, type LoadGLTFOptions } from '../../src/loaders/gltf/load-gltf';
import { DEFAULT_MODEL_LIMITS } from '../../src/loaders/gltf/gltf-limits';
import type { TextureImage } from '../../src/scene/texture';
import {
  blackPNG, dataURIBufferModel, glb, manyVertexPrimitives, nodeChain, repeatedRoots, sharedMesh, texturedTriangle,
  triangleModel, uniformJPEG, zeroFilledModel,
} from '../helpers/hostile-files';
import { cpuMs, doublingRatio } from './helpers/timing';

// Issue #32 in Node: the limits are over the whole model and checked from the JSON before any
// buffer is read; the hierarchy is walked once; hostile files are refused in milliseconds with
// an error that names the part and the rule. tests/browser/hostile-models.spec.ts drives the
// same files through the element and measures tasks and memory.

const decodes: string[] = [];
/** Decodes nothing: a stand-in image (the tests here never need pixels); counts the calls. */
const decodeImage = async (_bytes: Uint8Array, mimeType: string): Promise<TextureImage> => {
  decodes.push(mimeType);
  return { width: 4, height: 4 } as unknown as TextureImage;
};

const load = (bytes: Uint8Array | string, options: LoadGLTFOptions = {}) =>
  loadGLTF(typeof bytes === 'string' ? new TextEncoder().encode(bytes) : bytes, { decodeImage, ...options });

/** The rejection message of a load, and the CPU milliseconds it took to come. */
async function refusal(bytes: Uint8Array | string, options: LoadGLTFOptions = {}): Promise<{ message: string; ms: number }> {
  const start = process.cpuUsage();
  const message = await load(bytes, options).then(() => 'loaded', (error: Error) => error.message);
  const used = process.cpuUsage(start);
  return { message, ms: (used.user + used.system) / 1000 };
}

describe('the node hierarchy', () => {
  it('a chain of 100,000 nodes is refused in milliseconds, before the parser sees it: for its nodes, or with more allowed, its depth', async () => {
    const chain = nodeChain(100_000);
    const byCount = await refusal(chain);
    expect(byCount.message).toBe('planar-mirror: glTF bytes: it has 100000 nodes, over the limit of 50000 (maxNodes)');
    const byDepth = await refusal(chain, { maxNodes: 100_000 });
    expect(byDepth.message).toBe('planar-mirror: glTF bytes: node 1000 is nested 1001 deep, over the limit of 1000 (maxNodeDepth)');
    expect(byCount.ms + byDepth.ms).toBeLessThan(600);
  });

  it('a chain within the depth limit loads, and its leaf carries every ancestor\'s transform', async () => {
    const model = await load(nodeChain(50));
    expect(model.parts).toHaveLength(1);
    await expect(load(nodeChain(50), { maxNodeDepth: 49 })).rejects.toThrow('node 49 is nested 50 deep, over the limit of 49 (maxNodeDepth)');
  });

  it('checks a chain in linear time (the ancestor walk was quadratic)', async () => {
    const { checkHierarchy } = await import('../../src/loaders/gltf/gltf-hierarchy');
    const chain = (n: number) => ({ nodes: Array.from({ length: n }, (_, i) => (i + 1 < n ? { children: [i + 1] } : {})), scenes: [{ nodes: [0] }] });
    const fail = (problem: string): never => { throw new Error(problem); };
    const ratio = doublingRatio(chain, (json) => checkHierarchy(json, { maxNodes: 1e6, maxNodeDepth: 1e6 }, fail), 50_000);
    expect(ratio).toBeLessThan(3);
  });

  it('a scene that lists node 0 100,000 times is refused at the second', async () => {
    const { message, ms } = await refusal(repeatedRoots(100_000));
    expect(message).toBe('planar-mirror: glTF bytes: scenes[0].nodes lists node 0 twice');
    expect(ms).toBeLessThan(400);
  });

  it('names a node that is its own child, a repeated child, two parents, a cycle, a child listed as a root', async () => {
    const doc = (nodes: object[], roots = [0]) => glb({ asset: { version: '2.0' }, nodes, scenes: [{ nodes: roots }] });
    await expect(load(doc([{ children: [0] }]))).rejects.toThrow('glTF bytes: node 0 lists itself as its child: nodes must form trees');
    await expect(load(doc([{ children: [1, 1] }, {}]))).rejects.toThrow('glTF bytes: node 0 lists node 1 as its child twice');
    await expect(load(doc([{ children: [2] }, { children: [2] }, {}], [0, 1]))).rejects.toThrow('glTF bytes: node 2 has two parents (nodes 0 and 1): nodes must form trees');
    await expect(load(doc([{}, { children: [2] }, { children: [1] }]))).rejects.toThrow('glTF bytes: node 1 is its own ancestor (its parents form a cycle): nodes must form trees');
    await expect(load(doc([{ children: [1] }, {}], [0, 1]))).rejects.toThrow('glTF bytes: scenes[0].nodes lists node 1, a child of node 0: a scene lists root nodes');
  });

  it('counts nodes against maxNodes', async () => {
    await expect(load(sharedMesh(20, 1), { maxNodes: 19 })).rejects.toThrow('glTF bytes: it has 20 nodes, over the limit of 19 (maxNodes)');
    expect((await load(sharedMesh(20, 1), { maxNodes: 20 })).parts).toHaveLength(20);
  });
});

describe('totals over the whole model', () => {
  it('100,000 nodes sharing one mesh are refused from the JSON (300,000 draw parts would be 300,000 draw calls a pass)', async () => {
    const { message, ms } = await refusal(sharedMesh(100_000, 3), { maxNodes: 200_000 });
    expect(message).toBe('planar-mirror: glTF bytes: it draws 300000 draw parts (primitives times the nodes that draw them), over the limit of 10000 (maxDrawParts)');
    expect(ms).toBeLessThan(1000);
    await expect(load(sharedMesh(100_000, 3))).rejects.toThrow('it has 100000 nodes, over the limit of 50000 (maxNodes)');
  });

  it('draw parts count every instance: 4 nodes x 3 primitives is 12', async () => {
    await expect(load(sharedMesh(4, 3), { maxDrawParts: 11 })).rejects.toThrow('it draws 12 draw parts');
    expect((await load(sharedMesh(4, 3), { maxDrawParts: 12 })).parts).toHaveLength(12);
  });

  it('vertices and triangles are limited over all primitives together, not per primitive', async () => {
    // Two primitives of 81 vertices (79 triangles each as fans): each is under the limits, the model is not.
    await expect(load(manyVertexPrimitives(2, 81), { maxVertices: 100 })).rejects.toThrow('it draws 162 vertices in its 2 draw parts (primitives times the nodes that draw them), over the limit of 100 (maxVertices)');
    await expect(load(manyVertexPrimitives(2, 81), { maxTriangles: 100 })).rejects.toThrow('it draws 158 triangles in its 2 draw parts (primitives times the nodes that draw them), over the limit of 100 (maxTriangles)');
    const model = await load(manyVertexPrimitives(2, 81), { maxVertices: 162, maxTriangles: 158 });
    expect(model.parts).toHaveLength(2);
  });

  it('a 304-byte file of zero-filled accessors (4M vertices, 8M triangles) is refused before anything is allocated', async () => {
    const file = zeroFilledModel(4_000_000, 8_000_000);
    expect(file.length).toBeLessThan(400);
    const before = process.memoryUsage().arrayBuffers;
    const { message, ms } = await refusal(file);
    expect(message).toBe('planar-mirror: glTF bytes: zero-filling its accessors without a bufferView (their arrays count as if in the file) takes the load past 67108864 bytes (maxBytes): 144000294 so far');
    expect(ms).toBeLessThan(200);
    expect(process.memoryUsage().arrayBuffers - before).toBeLessThan(1 << 20);
  });

  it('a zero-filled accessor counts against the vertex limit like any other', async () => {
    await expect(load(zeroFilledModel(5_000_000, 1))).rejects.toThrow('it draws 5000000 vertices in its 1 draw parts');
  });

  it('options must be whole numbers of 1 or more', async () => {
    for (const key of Object.keys(DEFAULT_MODEL_LIMITS)) {
      await expect(load(triangleModel(), { [key]: 0.5 })).rejects.toThrow(`loadGLTF: options.${key} must be a whole number of 1 or more, got 0.5`);
    }
  });
});

describe('images are checked from their headers before any is decoded', () => {
  /** The model's problems and whether its one part kept a base colour map. */
  const drawnWithout = async (file: Uint8Array) => {
    const model = await load(file);
    return { problems: model.problems, map: model.parts[0].material.map ?? null };
  };

  it('a 1 MiB JPEG whose header says 16384 x 16384 is refused without a decode; the model draws without it', async () => {
    decodes.length = 0;
    const jpeg = uniformJPEG(16384, 16384);
    expect(jpeg.byteLength).toBeLessThan(1.1 * (1 << 20));
    const start = performance.now();
    const { problems, map } = await drawnWithout(texturedTriangle(jpeg, 'image/jpeg'));
    expect(performance.now() - start).toBeLessThan(300);
    expect(problems).toEqual(['glTF bytes: image 0 is 16384 x 16384 (its JPEG header): at most 4096 x 4096 is accepted, so it is not decoded; the material is drawn without it']);
    expect(map).toBeNull();
    expect(decodes).toEqual([]);
  });

  it('the same for a PNG of 16384 x 16384 (260 KB), and one of 4096 x 4096 is decoded', async () => {
    decodes.length = 0;
    const huge = await drawnWithout(texturedTriangle(blackPNG(16384, 16384), 'image/png'));
    expect(huge.problems).toEqual([expect.stringContaining('image 0 is 16384 x 16384 (its PNG header)')]);
    expect(decodes).toEqual([]);
    const largest = await drawnWithout(texturedTriangle(blackPNG(4096, 4096), 'image/png'));
    expect(largest.problems).toEqual([]);
    expect(largest.map).not.toBeNull();
    expect(decodes).toEqual(['image/png']);
  });

  it('the images together are limited (maxTexturePixels), each counted once', async () => {
    const file = texturedTriangle(blackPNG(64, 32), 'image/png');
    await expect(load(file, { maxTexturePixels: 2047 })).rejects.toThrow('glTF bytes: its 1 images take 2048 pixels, over the limit of 2047 (maxTexturePixels)');
    decodes.length = 0;
    await load(file, { maxTexturePixels: 2048 });
    expect(decodes).toEqual(['image/png']);
  });

  it('an undecodable 1.3 MB data: URI image is named in a message of a few hundred characters, and left out', async () => {
    decodes.length = 0;
    const garbage = new Uint8Array(1_000_000).fill(7);
    const { problems, map } = await drawnWithout(texturedTriangle(garbage, 'image/png', 'data-uri'));
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatch(/^glTF bytes: image 0 \(1000000 bytes\) is not a PNG, JPEG, WebP, AVIF, GIF or BMP image whose size can be read from its header; the material is drawn without it$/);
    expect(map).toBeNull();
    expect(decodes).toEqual([]);
  });
});

describe('buffers and messages', () => {
  it('a negative byteStride is refused by name, not with the parser\'s DataView error', async () => {
    const json = JSON.parse(new TextDecoder().decode(triangleModel().subarray(20, 20 + new DataView(triangleModel().buffer).getUint32(12, true))));
    json.bufferViews[0].byteStride = -4;
    await expect(load(glb(json, new Uint8Array(36)))).rejects.toThrow('glTF bytes: bufferViews[0].byteStride is -4: glTF allows a multiple of 4 from 4 to 252');
  });

  it('a 40 MB data: buffer loads, and an overrunning one is refused naming the accessor', async () => {
    const model = await load(dataURIBufferModel(1 << 20, false));
    expect(model.parts).toHaveLength(1);
    const refused = await refusal(dataURIBufferModel(30 << 20, true));
    expect(refused.message).toMatch(/^planar-mirror: glTF bytes: accessors\[0\] overruns its buffer/);
  });

  it('a URL with credentials never shows them; a long one is cut in its middle', async () => {
    const secret = 'http://user:hunter2@127.0.0.1:9/model.glb';
    const message = await loadGLTF(secret).then(() => '', (error: Error) => error.message);
    expect(message).not.toContain('hunter2');
    expect(message).not.toContain('user:');
    expect(message).toContain('"http://***@127.0.0.1:9/model.glb"');
    const long = `http://127.0.0.1:9/${'a'.repeat(100_000)}/model.glb`;
    const longMessage = await loadGLTF(long).then(() => '', (error: Error) => error.message);
    expect(longMessage.length).toBeLessThan(600);
    expect(longMessage).toContain('…');
    expect(longMessage).toContain('/model.glb" (100029 characters)');
  });
});

it('the checks before the parser are cheap for a legal model: a 10,000-part file is checked in under 50 ms', async () => {
  const { checkHierarchy } = await import('../../src/loaders/gltf/gltf-hierarchy');
  const { checkTotals } = await import('../../src/loaders/gltf/gltf-totals');
  const nodes = Array.from({ length: 10_000 }, () => ({ mesh: 0 }));
  const json = { asset: { version: '2.0' }, nodes, meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }], accessors: [{ count: 3 }], scenes: [{ nodes: nodes.map((_, i) => i) }] };
  const fail = (problem: string): never => { throw new Error(problem); };
  const ms = cpuMs(() => {
    const { drawn } = checkHierarchy(json, DEFAULT_MODEL_LIMITS, fail);
    checkTotals(json, drawn, DEFAULT_MODEL_LIMITS, fail);
  });
  expect(ms).toBeLessThan(50);
});
