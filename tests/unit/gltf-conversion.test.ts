import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { toFloat32, toLinearRGBA } from '../../src/loaders/gltf/accessor-arrays';
import { unweldFlat } from '../../src/loaders/gltf/flat-normals';
import { readGLB } from '../../src/loaders/gltf/glb-container';
import { boundsOfParts, frameBounds, MIN_FRAMED_RADIUS } from '../../src/loaders/gltf/model-bounds';
import type { ModelPart } from '../../src/loaders/gltf/model-part';
import { ModelTransform } from '../../src/scene/model-transform';
import { MODE_TRIANGLE_FAN, MODE_TRIANGLE_STRIP, MODE_TRIANGLES, toTriangleList } from '../../src/loaders/gltf/triangle-lists';
import { DEFAULT_GLTF_MATERIAL } from '../../src/loaders/gltf/gltf-materials';
import { expectNear } from './helpers/near';

// The pure halves of the glTF conversion: accessor components to floats, triangle lists, flat
// normals, the GLB container, bounds under node matrices, and framing.

describe('toFloat32 (accessor components to floats)', () => {
  it('maps normalized signed integers to -1..1, clamping the most negative value to -1', () => {
    expectNear(toFloat32(new Int8Array([-128, -127, 0, 127]), true), [-1, -1, 0, 1]);
    expectNear(toFloat32(new Int16Array([-32768, -32767, 16384, 32767]), true), [-1, -1, 16384 / 32767, 1]);
  });

  it('maps normalized unsigned integers to 0..1', () => {
    expectNear(toFloat32(new Uint8Array([0, 51, 255]), true), [0, 0.2, 1]);
    expectNear(toFloat32(new Uint16Array([0, 65535]), true), [0, 1]);
  });

  it('keeps unnormalized integers as they are (KHR_mesh_quantization positions)', () => {
    expectNear(toFloat32(new Int16Array([-300, 7, 32767]), false), [-300, 7, 32767]);
    expectNear(toFloat32(new Uint8Array([200]), false), [200]);
  });

  it('copies a Float32Array (the result may be changed without touching the input)', () => {
    const input = new Float32Array([1, 2]);
    const out = toFloat32(input, false);
    out[0] = 9;
    expect(input[0]).toBe(1);
  });

  it('makes RGBA of RGB colours with alpha 1, and keeps RGBA', () => {
    expectNear(toLinearRGBA(new Uint8Array([255, 0, 51, 0, 255, 0]), true, 3), [1, 0, 0.2, 1, 0, 1, 0, 1]);
    expectNear(toLinearRGBA(new Uint16Array([0, 65535, 0, 32768]), true, 4), [0, 1, 0, 32768 / 65535]);
  });
});

describe('toTriangleList', () => {
  it('keeps a triangle list and refuses one whose length is not a multiple of 3', () => {
    expect(toTriangleList(MODE_TRIANGLES, [0, 1, 2, 2, 1, 3], 'w')).toEqual([0, 1, 2, 2, 1, 3]);
    expect(() => toTriangleList(MODE_TRIANGLES, [0, 1, 2, 3], 'mesh 0 primitive 1')).toThrow(/mesh 0 primitive 1: 4 vertices in a triangle list/);
  });

  it('turns a strip into triangles of one winding (every odd one swaps its last two)', () => {
    expect(toTriangleList(MODE_TRIANGLE_STRIP, [0, 1, 2, 3, 4], 'w')).toEqual([0, 1, 2, 1, 3, 2, 2, 3, 4]);
  });

  it('turns a fan into triangles around its first vertex', () => {
    expect(toTriangleList(MODE_TRIANGLE_FAN, [0, 1, 2, 3], 'w')).toEqual([1, 2, 0, 2, 3, 0]);
  });

  it('gives no triangles for fewer than three vertices', () => {
    expect(toTriangleList(MODE_TRIANGLE_STRIP, [0, 1], 'w')).toEqual([]);
    expect(toTriangleList(MODE_TRIANGLE_FAN, [], 'w')).toEqual([]);
  });
});

describe('unweldFlat (flat normals for a primitive without them)', () => {
  it('gives every triangle three vertices of its own with its face normal', () => {
    // Two triangles sharing an edge, one in z = 0 (normal +z), one folded up into x = 1 (normal +x).
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 1, 0, -1]);
    const mesh = unweldFlat({ positions, uvs: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]), uvs1: null, colors: null, skin: null, morphTargets: null }, [0, 1, 2, 1, 3, 2]);
    expect(mesh.positions.length).toBe(18);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 3, 4, 5]);
    expectNear(mesh.normals, [0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 0, 0]);
    expectNear(mesh.uvs!, [0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1, 1]);
    expect(mesh.colors).toBeUndefined();
  });

  it('gives a triangle without area the normal (0, 1, 0), not NaN', () => {
    const mesh = unweldFlat({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0]), uvs: null, uvs1: null, colors: null, skin: null, morphTargets: null }, [0, 1, 2]);
    expectNear(mesh.normals, [0, 1, 0, 0, 1, 0, 0, 1, 0]);
  });
});

describe('readGLB', () => {
  function glb(json: string, totalLength?: number): Uint8Array {
    const text = new TextEncoder().encode(json.padEnd(Math.ceil(json.length / 4) * 4, ' '));
    const bytes = new Uint8Array(20 + text.length);
    const view = new DataView(bytes.buffer);
    view.setUint32(0, 0x46546c67, true);
    view.setUint32(4, 2, true);
    view.setUint32(8, totalLength ?? bytes.length, true);
    view.setUint32(12, text.length, true);
    view.setUint32(16, 0x4e4f534a, true);
    bytes.set(text, 20);
    return bytes;
  }

  it('finds the JSON chunk', () => {
    const { json, bin } = readGLB(glb('{"asset":{}}'), 'f');
    expect(new TextDecoder().decode(json).trim()).toBe('{"asset":{}}');
    expect(bin).toBeNull();
  });

  it('names the file and both lengths when the file is shorter than its header says', () => {
    const bytes = glb('{}', 1000);
    expect(() => readGLB(bytes, '"a.glb"')).toThrow(PlanarMirrorError);
    expect(() => readGLB(bytes, '"a.glb"')).toThrow(/glTF "a.glb": truncated GLB: its header says 1000 bytes, 24 arrived/);
  });

  it('refuses a chunk that runs past the end, and a file too short for its headers', () => {
    const bytes = glb('{"asset":{}}');
    new DataView(bytes.buffer).setUint32(12, 400, true);
    expect(() => readGLB(bytes, 'f')).toThrow(/chunk 0 says 400 bytes from byte 20, the file ends at 32/);
    expect(() => readGLB(bytes.subarray(0, 12), 'f')).toThrow(/12 bytes is truncated/);
  });
});

function part(positions: number[], matrix: mat4): ModelPart {
  return {
    mesh: { positions: new Float32Array(positions), normals: new Float32Array(positions.length), indices: new Uint16Array(0) },
    material: DEFAULT_GLTF_MATERIAL,
    node: 0,
    skin: -1,
    matrix,
    world: mat4.create(),
    deformation: null,
    instances: null,
  };
}

describe('boundsOfParts (a model\'s bounds under its node matrices)', () => {
  it('transforms every vertex: a rotated part gives its exact bounds, not a rotated box', () => {
    // A 45-degree turn about Z of the x axis from -1 to 1: a diagonal, x and y within ±sqrt(1/2).
    const turn = mat4.fromZRotation(mat4.create(), Math.PI / 4);
    const bounds = boundsOfParts([part([-1, 0, 0, 1, 0, 0], turn)]);
    expectNear(bounds.min, [-Math.SQRT1_2, -Math.SQRT1_2, 0]);
    expectNear(bounds.max, [Math.SQRT1_2, Math.SQRT1_2, 0]);
  });

  it('joins the parts and applies the model matrix after the node matrices', () => {
    const up = mat4.fromTranslation(mat4.create(), [0, 2, 0]);
    const twice = mat4.fromScaling(mat4.create(), [2, 2, 2]);
    const bounds = boundsOfParts([part([0, 0, 0], mat4.create()), part([1, 1, 1], up)], twice);
    expectNear(bounds.min, [0, 0, 0]);
    expectNear(bounds.max, [2, 6, 2]);
  });

  it('gives zero bounds for no parts', () => {
    expect(boundsOfParts([])).toEqual({ min: [0, 0, 0], max: [0, 0, 0] });
  });
});

describe('frameBounds', () => {
  it('aims at the centre from where the bounding sphere touches the view cone', () => {
    const { target, distance } = frameBounds({ min: [-1, 0, -1], max: [1, 2, 1] }, Math.PI / 2);
    expectNear(target, [0, 1, 0]);
    // Half diagonal sqrt(3); sin(45°) = sqrt(1/2).
    expectNear(distance, Math.sqrt(3) / Math.SQRT1_2);
  });

  it('stands back 1 / sin(fovY / 2) radii', () => {
    expectNear(frameBounds({ min: [0, 0, 0], max: [0, 0, 2] }, Math.PI / 3).distance, 1 / Math.sin(Math.PI / 6));
  });

  it('stands off a point by the smallest framed radius', () => {
    expectNear(frameBounds({ min: [3, 3, 3], max: [3, 3, 3] }, Math.PI / 2).distance, MIN_FRAMED_RADIUS / Math.SQRT1_2);
  });
});

describe('ModelTransform', () => {
  it('rebuilds the matrix only when position, rotation or scale changed', () => {
    const transform = new ModelTransform();
    const first = transform.matrix();
    const version = transform.version;
    expect(transform.matrix()).toBe(first);
    expect(transform.version).toBe(version);
    transform.position[1] = 2;
    transform.scale[0] = 3;
    const moved = transform.matrix();
    expect(transform.version).toBe(version + 1);
    expectNear(moved, [3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1]);
  });

  it('refuses a non-finite value, naming the three vectors', () => {
    const transform = new ModelTransform();
    transform.rotation[2] = Number.NaN;
    expect(() => transform.matrix()).toThrow(/rotation \(0, 0, NaN\)/);
  });
});
