import { readFileSync } from 'node:fs';
import { vec3 } from 'gl-matrix';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { loadGLTF, type LoadGLTFOptions } from '../../src/loaders/gltf/load-gltf';
import type { GLTFModel } from '../../src/loaders/gltf/gltf-model';
import { Texture, type TextureImage } from '../../src/scene/texture';
import { expectNear } from './helpers/near';

// loadGLTF in Node on the committed fixtures (scripts/make-gltf-fixtures.mjs), through the real
// parser and decoders, with images "decoded" by a stand-in of their PNG size and fetch answered
// from the repository's files. The browser tests (tests/browser/gltf.spec.ts) draw them.

const root = new URL('../../', import.meta.url);
const read = (path: string): Uint8Array => new Uint8Array(readFileSync(new URL(path, root)));
const asFile = (path: string): File => new File([read(path) as BlobPart], path.split('/').pop()!);

/** Decodes nothing: a stand-in image of the PNG's size, and a count of the decodes. */
function fakeDecoder() {
  const calls: string[] = [];
  const decodeImage = async (bytes: Uint8Array, mimeType: string): Promise<TextureImage> => {
    calls.push(mimeType);
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    return { width: view.getUint32(16), height: view.getUint32(20) } as unknown as TextureImage;
  };
  return { calls, decodeImage };
}

const load = (path: string, options: LoadGLTFOptions = {}): Promise<GLTFModel> =>
  loadGLTF(asFile(path), { decodeImage: fakeDecoder().decodeImage, ...options });

/** fetch answered from the repository's files under http://test/ (404 for missing ones). */
function serveRepository(): string[] {
  const requests: string[] = [];
  vi.stubGlobal('fetch', async (input: string) => {
    requests.push(input);
    const path = new URL(input).pathname.slice(1);
    try {
      return new Response(read(path) as BodyInit, { status: 200 });
    } catch {
      return new Response('not found', { status: 404 });
    }
  });
  return requests;
}

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('loadGLTF: the fixtures', () => {
  it('reads the textured box: 24 vertices, 12 triangles, uvs, its texture, its node translation', async () => {
    const { calls, decodeImage } = fakeDecoder();
    const model = await loadGLTF(asFile('public/models/textured-box.glb'), { decodeImage });
    expect(model.parts.length).toBe(1);
    const [{ mesh, material, matrix }] = model.parts;
    expect(mesh.positions.length).toBe(24 * 3);
    expect(mesh.indices.length).toBe(36);
    expect(mesh.uvs!.length).toBe(48);
    expect(material.map).toBeInstanceOf(Texture);
    expect([material.map!.width, material.map!.height, material.map!.colorSpace, material.map!.uvSet]).toEqual([8, 8, 'srgb', 0]);
    expect(calls).toEqual(['image/png']);
    expectNear(matrix, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.75, 0, 1]);
    const bounds = model.worldBounds();
    expectNear(bounds.min, [-0.5, 0.25, -0.5]);
    expectNear(bounds.max, [0.5, 1.25, 0.5]);
  });

  it('places the hierarchy\'s child under its parent\'s rotation and scale', async () => {
    const model = await load('public/models/hierarchy.glb');
    expect(model.parts.length).toBe(2);
    const [parent, child] = model.parts;
    // Parent: T(0, 0.5, 0) R_y(90°) S(2); child: T(0.75, 0, 0) S(0.25) → origin at (0, 0.5, -1.5).
    expectNear([parent.matrix[12], parent.matrix[13], parent.matrix[14]], [0, 0.5, 0], 1e-6);
    expectNear([child.matrix[12], child.matrix[13], child.matrix[14]], [0, 0.5, -1.5], 1e-6);
    expectNear([child.matrix[0], child.matrix[1], child.matrix[2]], [0, 0, -0.5], 1e-6);
    expect(child.material.color).toEqual([expect.closeTo(0.9, 6), expect.closeTo(0.05, 6), expect.closeTo(0.05, 6)]);
    const bounds = model.worldBounds();
    expectNear(bounds.min, [-0.5, 0, -1.75], 1e-6);
    expectNear(bounds.max, [0.5, 1, 0.5], 1e-6);
  });

  it('gives the non-indexed pyramid flat normals, one per triangle', async () => {
    const { parts } = await load('public/models/non-indexed.glb');
    const { mesh } = parts[0];
    expect(mesh.positions.length).toBe(18 * 3);
    expect(Array.from(mesh.indices)).toEqual(Array.from({ length: 18 }, (_, i) => i));
    // The base's two triangles face down.
    expectNear(mesh.normals.subarray(12 * 3, 18 * 3), new Array(6).fill([0, -1, 0]).flat());
    // The front face (+z side) leans towards +z and up.
    expect(mesh.normals[2]).toBeGreaterThan(0.5);
    expect(mesh.normals[1]).toBeGreaterThan(0.5);
  });

  it('turns normalized byte colours into linear RGBA, one per vertex', async () => {
    const { parts } = await load('public/models/vertex-colors.glb');
    const colors = parts[0].mesh.colors!;
    expect(colors.length).toBe(24 * 4);
    expectNear(colors.subarray(0, 4), [1, 1, 0, 1]); // +Z yellow
    expectNear(colors.subarray(8 * 4, 8 * 4 + 4), [1, 0, 0, 1]); // +X red
  });

  it('reads the alpha mask material', async () => {
    const { parts } = await load('public/models/alpha-mask.glb');
    const { material } = parts[0];
    expect([material.alphaMode, material.alphaCutoff, material.doubleSided, material.map?.colorSpace]).toEqual(['mask', 0.5, true, 'srgb']);
  });

  it.each(['draco', 'meshopt'])('decodes the %s box to the same triangles as the plain one', async (kind) => {
    const plain = (await load('public/models/textured-box.glb')).parts[0];
    const packed = (await load(`public/models/textured-box-${kind}.glb`)).parts[0];
    expect(packed.mesh.indices.length).toBe(plain.mesh.indices.length);
    // meshopt's encoder quantizes positions (KHR_mesh_quantization) and moves the scale into
    // the node: compare the corners in the model's space.
    const corners = ({ mesh, matrix }: typeof plain): string[] => {
      const list: string[] = [];
      const p = vec3.create();
      for (let i = 0; i < mesh.indices.length; i++) {
        const v = mesh.indices[i];
        vec3.transformMat4(p, [mesh.positions[v * 3], mesh.positions[v * 3 + 1], mesh.positions[v * 3 + 2]], matrix);
        list.push(`${Array.from(p, (x) => x.toFixed(2)).join(',')}|${mesh.uvs![v * 2].toFixed(2)},${mesh.uvs![v * 2 + 1].toFixed(2)}`);
      }
      return list;
    };
    // The same corners (position and uv, to the encoders' quantization), as a multiset.
    expect(corners(packed).sort()).toEqual(corners(plain).sort());
  });

  it('reads triangle strips and fans with 8-bit indices', async () => {
    const { parts } = await load('tests/fixtures/gltf/strip-fan.gltf');
    expect(parts.length).toBe(2);
    const [strip, fan] = parts.map((p) => Array.from(p.mesh.positions));
    // Unwelded (no normals): strip (0, 1, 2), (1, 3, 2); fan (1, 2, 0), (2, 3, 0).
    expect(strip).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    expect(fan).toEqual([3, 0, 0, 3, 1, 0, 2, 0, 0, 3, 1, 0, 2, 1, 0, 2, 0, 0]);
    expectNear(parts[0].mesh.normals, new Array(6).fill([0, 0, 1]).flat());
    expectNear(parts[1].mesh.normals, new Array(6).fill([0, 0, 1]).flat());
  });

  it('reads interleaved attributes and applies a sparse accessor', async () => {
    const { mesh } = (await load('tests/fixtures/gltf/sparse-interleaved.gltf')).parts[0];
    expect(Array.from(mesh.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 2, 0]);
  });

  it('reads KHR_mesh_quantization: normalized short positions, byte normals, byte uvs', async () => {
    const model = await load('tests/fixtures/gltf/quantized.gltf');
    const { mesh } = model.parts[0];
    expectNear(mesh.positions, [0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expectNear(mesh.normals, [0, 0, 1, 0, 0, 1, 0, 0, 1]);
    expectNear(mesh.uvs!, [0, 1, 1, 1, 0, 0]);
    expectNear(model.worldBounds().max, [2, 2, 0]);
  });

  it('resolves a .gltf\'s external .bin and .png relative to its own URL', async () => {
    const requests = serveRepository();
    const { calls, decodeImage } = fakeDecoder();
    const model = await loadGLTF('http://test/public/models/external/textured-box.gltf', { decodeImage });
    expect(requests.sort()).toEqual([
      'http://test/public/models/external/textured-box.bin',
      'http://test/public/models/external/textured-box.gltf',
      'http://test/public/models/external/textured-box.png',
    ]);
    expect(calls).toEqual(['image/png']);
    expect(model.parts[0].mesh.indices.length).toBe(36);
  });

  it('places the model by its options and reports progress up to 1, fetch then parse', async () => {
    const fractions: number[] = [];
    const phases: string[] = [];
    const model = await load('public/models/textured-box.glb', {
      position: [1, 0, 0], scale: [2, 2, 2], castsShadow: false,
      progress: (f, phase) => { fractions.push(f); phases.push(phase); },
    });
    expect(fractions[0]).toBe(0);
    expect(fractions.at(-1)).toBe(1);
    // Never back; a report repeats a fraction only to name a new phase.
    expect(fractions.every((f, i) => i === 0 || f > fractions[i - 1] || (f === fractions[i - 1] && phases[i] !== phases[i - 1]))).toBe(true);
    expect(phases[0]).toBe('fetch');
    expect(phases.at(-1)).toBe('parse');
    const firstParse = phases.indexOf('parse');
    expect(phases.slice(0, firstParse).every((phase) => phase === 'fetch')).toBe(true);
    expect(phases.slice(firstParse).every((phase) => phase === 'parse')).toBe(true);
    expect(fractions[firstParse]).toBe(0.7);
    expect(model.castsShadow).toBe(false);
    expectNear(model.worldBounds().min, [0, 0.5, -1]);
  });
});

describe('loadGLTF: bad files', () => {
  const cases: [string, RegExp][] = [
    ['malformed.gltf', /glTF "malformed.gltf" is not valid JSON/],
    ['truncated.glb', /glTF "truncated.glb": truncated GLB: its header says 2144 bytes, 1072 arrived/],
    ['overrun.gltf', /glTF "overrun.gltf": accessors\[0\] overruns its buffer: 100 elements of 12 bytes \(stride 12\) end at byte 1200 of bufferView 0, which has 36/],
    ['index-out-of-range.gltf', /glTF "index-out-of-range.gltf": mesh 0 primitive 0: index 5 \(at 2\) names no vertex \(there are 3\)/],
    ['nan-positions.gltf', /glTF "nan-positions.gltf": mesh 0 primitive 0: POSITION of vertex 1 is not finite \(NaN\)/],
    ['unsupported-extension.gltf', /glTF "unsupported-extension.gltf": requires the extension "EXT_lights_image_based", which is not supported/],
    ['node-cycle.gltf', /glTF "node-cycle.gltf": node 0 has two parents|is its own ancestor/],
  ];
  it.each(cases)('%s is refused with its name and problem', async (file, message) => {
    const result = load(`tests/fixtures/gltf/${file}`);
    await expect(result).rejects.toThrow(PlanarMirrorError);
    await expect(result).rejects.toThrow(message);
  });

  it('names the buffer and the image that 404', async () => {
    serveRepository();
    await expect(loadGLTF('http://test/tests/fixtures/gltf/missing-buffer.gltf')).rejects.toThrow(
      /glTF "http:\/\/test\/tests\/fixtures\/gltf\/missing-buffer.gltf": "missing.bin": could not fetch it: HTTP 404/);
    await expect(loadGLTF('http://test/tests/fixtures/gltf/missing-image.gltf')).rejects.toThrow(/"missing.png": could not fetch it: HTTP 404/);
  });

  it('stops at maxBytes, counting the file and what it names', async () => {
    await expect(load('public/models/textured-box.glb', { maxBytes: 1000 })).rejects.toThrow(/2144 bytes, over the 1000-byte limit \(maxBytes\)/);
    serveRepository();
    // The .gltf itself is 2092 bytes; its .bin (840) takes the load past 2500.
    await expect(loadGLTF('http://test/public/models/external/textured-box.gltf', { maxBytes: 2500, decodeImage: fakeDecoder().decodeImage }))
      .rejects.toThrow(/textured-box.(bin|png)".*past 2500 bytes \(maxBytes\)/);
  });

  it('refuses more vertices than maxVertices', async () => {
    await expect(load('public/models/textured-box.glb', { maxVertices: 20 })).rejects.toThrow(/24 vertices, over the limit of 20 \(maxVertices\)|over the limit of 20/);
  });

  it('refuses an external file named by a file read from memory', async () => {
    await expect(load('public/models/external/textured-box.gltf')).rejects.toThrow(/names the external file "textured-box.bin"/);
  });

  it('names a Blob "blob" and bytes "bytes"', async () => {
    await expect(loadGLTF(new Blob(['{'])) ).rejects.toThrow(/glTF blob is not valid JSON/);
    await expect(loadGLTF(new TextEncoder().encode('[').buffer)).rejects.toThrow(/glTF bytes is not valid JSON/);
  });

  it('rejects with the signal\'s reason when aborted', async () => {
    const controller = new AbortController();
    const reason = new Error('stop');
    controller.abort(reason);
    await expect(load('public/models/textured-box.glb', { signal: controller.signal })).rejects.toBe(reason);
  });

  it('refuses a bad limit option, naming it', async () => {
    await expect(load('public/models/textured-box.glb', { maxBytes: -1 })).rejects.toThrow(/options.maxBytes must be a whole number of 1 or more, got -1/);
  });
});
