import { crc32, deflateSync } from 'node:zlib';

// Hostile (and degenerate) glTF files and images, made when a test runs: the red-team inputs of
// issue #32, shared by the Node tests (tests/unit/gltf-hostile.test.ts) and the browser tests
// (tests/browser/hostile-models.spec.ts). Nothing large is committed.

type JSONValue = Record<string, unknown>;

/** A GLB of `json` and an optional BIN chunk (both padded to 4 bytes, as the format requires). */
export function glb(json: JSONValue, bin: Uint8Array | null = null): Uint8Array {
  const text = Buffer.from(JSON.stringify(json));
  const jsonChunk = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const binChunk = bin === null ? null : Buffer.concat([bin, Buffer.alloc((4 - (bin.length % 4)) % 4)]);
  const length = 12 + 8 + jsonChunk.length + (binChunk === null ? 0 : 8 + binChunk.length);
  const header = Buffer.alloc(12);
  header.write('glTF', 0, 'ascii');
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(length, 8);
  const chunkHeader = (bytes: number, type: number) => {
    const out = Buffer.alloc(8);
    out.writeUInt32LE(bytes, 0);
    out.writeUInt32LE(type, 4);
    return out;
  };
  const parts = [header, chunkHeader(jsonChunk.length, 0x4e4f534a), jsonChunk];
  if (binChunk !== null) parts.push(chunkHeader(binChunk.length, 0x004e4942), binChunk);
  return new Uint8Array(Buffer.concat(parts));
}

/** One triangle `size` wide in x (and a little in y and z), its three positions as BIN bytes. */
function triangleBin(size = 1): Uint8Array {
  return new Uint8Array(new Float32Array([0, 0, 0, size, 0, 0, 0, size / 2, size / 4]).buffer);
}

/** The buffer, view, accessor and mesh of {@link triangleBin}, to extend. */
function triangleDocument(size = 1): JSONValue & { nodes: JSONValue[] } {
  return {
    asset: { version: '2.0' },
    buffers: [{ byteLength: 36 }],
    bufferViews: [{ buffer: 0, byteLength: 36 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [size, size / 2, size / 4] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    nodes: [],
  };
}

/** A triangle `size` units wide: a GLB that loads (the good model, or a huge or tiny one). */
export function triangleModel(size = 1): Uint8Array {
  const json = triangleDocument(size);
  json.nodes.push({ mesh: 0 });
  json.scenes = [{ nodes: [0] }];
  return glb(json, triangleBin(size));
}

/** Every vertex at one point: a model with no extent. */
export function pointModel(): Uint8Array {
  const json = triangleDocument(0);
  json.nodes.push({ mesh: 0 });
  json.scenes = [{ nodes: [0] }];
  return glb(json, new Uint8Array(36));
}

/** Row 1: `length` nodes, each the child of the previous, the triangle on the last. */
export function nodeChain(length: number): Uint8Array {
  const json = triangleDocument();
  for (let n = 0; n < length; n++) json.nodes.push(n + 1 < length ? { children: [n + 1] } : { mesh: 0 });
  json.scenes = [{ nodes: [0] }];
  return glb(json, triangleBin());
}

/** Row 2: the scene lists node 0 `times` times. */
export function repeatedRoots(times: number): Uint8Array {
  const json = triangleDocument();
  json.nodes.push({ mesh: 0 });
  json.scenes = [{ nodes: new Array<number>(times).fill(0) }];
  return glb(json, triangleBin());
}

/** Row 3: `count` root nodes sharing one mesh of `primitives` triangle primitives. */
export function sharedMesh(count: number, primitives = 3): Uint8Array {
  const json = triangleDocument();
  json.meshes = [{ primitives: Array.from({ length: primitives }, () => ({ attributes: { POSITION: 0 } })) }];
  for (let n = 0; n < count; n++) json.nodes.push({ mesh: 0, translation: [n % 100, 0, Math.floor(n / 100)] });
  json.scenes = [{ nodes: json.nodes.map((_, n) => n) }];
  return glb(json, triangleBin());
}

/** Row 4: a tiny .gltf whose accessors have no bufferView: `vertices` zero positions, `triangles` zero indices. */
export function zeroFilledModel(vertices: number, triangles: number): string {
  return JSON.stringify({
    asset: { version: '2.0' },
    accessors: [
      { componentType: 5126, count: vertices, type: 'VEC3', min: [0, 0, 0], max: [0, 0, 0] },
      { componentType: 5125, count: triangles * 3, type: 'SCALAR' },
    ],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
  });
}

/** Row 5: one mesh of `primitives` primitives of `vertices` vertices each (a fan of triangles). */
export function manyVertexPrimitives(primitives: number, vertices: number): Uint8Array {
  const positions = new Float32Array(vertices * 3);
  for (let i = 0; i < vertices; i++) positions.set([Math.cos(i), Math.sin(i), i / vertices], i * 3);
  const json = {
    asset: { version: '2.0' },
    buffers: [{ byteLength: positions.byteLength }],
    bufferViews: [{ buffer: 0, byteLength: positions.byteLength }],
    accessors: [{ bufferView: 0, componentType: 5126, count: vertices, type: 'VEC3', min: [-1, -1, 0], max: [1, 1, 1] }],
    meshes: [{ primitives: Array.from({ length: primitives }, () => ({ attributes: { POSITION: 0 }, mode: 6 })) }],
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
  };
  return glb(json, new Uint8Array(positions.buffer));
}

/** A textured triangle whose one image is `image` (as a data: URI of `mimeType`, or in the GLB's BIN). */
export function texturedTriangle(image: Uint8Array, mimeType: string, embed: 'bufferView' | 'data-uri' = 'bufferView'): Uint8Array {
  const json = triangleDocument();
  const uvs = new Uint8Array(new Float32Array([0, 0, 1, 0, 0, 1]).buffer);
  const bin = Buffer.concat([triangleBin(), uvs, embed === 'bufferView' ? image : Buffer.alloc(0)]);
  json.buffers = [{ byteLength: bin.length }];
  json.bufferViews = [
    { buffer: 0, byteLength: 36 },
    { buffer: 0, byteOffset: 36, byteLength: 24 },
    ...(embed === 'bufferView' ? [{ buffer: 0, byteOffset: 60, byteLength: image.length }] : []),
  ];
  (json.accessors as JSONValue[]).push({ bufferView: 1, componentType: 5126, count: 3, type: 'VEC2' });
  json.meshes = [{ primitives: [{ attributes: { POSITION: 0, TEXCOORD_0: 1 }, material: 0 }] }];
  json.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
  json.textures = [{ source: 0 }];
  json.images = [embed === 'bufferView'
    ? { bufferView: 2, mimeType }
    : { uri: `data:${mimeType};base64,${Buffer.from(image).toString('base64')}` }];
  json.nodes.push({ mesh: 0 });
  json.scenes = [{ nodes: [0] }];
  return glb(json, new Uint8Array(bin));
}

/** Row 10: a .gltf whose triangle's buffer is a data: URI of `bytes` bytes (`overrun`: its accessor reads past it). */
export function dataURIBufferModel(bytes: number, overrun: boolean): string {
  const buffer = Buffer.alloc(bytes);
  Buffer.from(triangleBin().buffer).copy(buffer);
  const json = triangleDocument();
  json.buffers = [{ byteLength: bytes, uri: `data:application/octet-stream;base64,${buffer.toString('base64')}` }];
  if (overrun) (json.accessors as JSONValue[])[0].byteOffset = bytes;
  json.nodes.push({ mesh: 0 });
  json.scenes = [{ nodes: [0] }];
  return JSON.stringify(json);
}

/**
 * A real, decodable baseline JPEG of one grey level, `width` x `height`, in about
 * width x height / 256 bytes: one component, Huffman tables of a single one-bit code each (DC
 * difference 0, end of block), so every 8 x 8 block is two zero bits. A 16384 x 16384 image is
 * 1 MiB, and decoding it would take a gigabyte (issue #32, row 6).
 */
export function uniformJPEG(width: number, height: number): Uint8Array {
  const segment = (marker: number, payload: number[]) => Buffer.from([0xff, marker, (payload.length + 2) >> 8, (payload.length + 2) & 0xff, ...payload]);
  const blocks = Math.ceil(width / 8) * Math.ceil(height / 8);
  return new Uint8Array(Buffer.concat([
    Buffer.from([0xff, 0xd8]),
    segment(0xdb, [0x00, ...new Array<number>(64).fill(1)]),
    segment(0xc0, [8, height >> 8, height & 0xff, width >> 8, width & 0xff, 1, 1, 0x11, 0]),
    // DC table 0 and AC table 0: one code of length 1, for symbol 0 (category 0; end of block).
    segment(0xc4, [0x00, 1, ...new Array<number>(15).fill(0), 0x00]),
    segment(0xc4, [0x10, 1, ...new Array<number>(15).fill(0), 0x00]),
    segment(0xda, [1, 1, 0x00, 0, 63, 0]),
    Buffer.alloc(Math.ceil((blocks * 2) / 8)),
    Buffer.from([0xff, 0xd9]),
  ]));
}

/** A real, decodable greyscale PNG of zeros, `width` x `height` (16384 x 16384 deflates to about 260 KB). */
export function blackPNG(width: number, height: number): Uint8Array {
  const row = width + 1;
  const rows = Buffer.alloc(row * height);
  const chunk = (type: string, data: Buffer) => {
    const length = Buffer.alloc(4);
    length.writeUInt32BE(data.length);
    const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(crc32(body));
    return Buffer.concat([length, body, crc]);
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 0, 0, 0, 0], 8);
  return new Uint8Array(Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header), chunk('IDAT', deflateSync(rows, { level: 9 })), chunk('IEND', Buffer.alloc(0)),
  ]));
}
