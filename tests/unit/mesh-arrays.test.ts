import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { meshDataFrom } from '../../src/geometry/mesh-arrays';
import { MeshObject, MIN_SCALE } from '../../src/scene/mesh-object';
import { checkMeshObjectOptions } from '../../src/scene/mesh-object-options';

// Mesh arrays and object options from script: refused with a clear error, never wrapped or
// passed on as NaN.

const QUAD = { positions: [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], indices: [0, 1, 2, 0, 2, 3] };

describe('meshDataFrom', () => {
  it('copies a good mesh into float32 and the smallest index type, normals computed or normalised', () => {
    const data = meshDataFrom(QUAD);
    expect(data.indices).toBeInstanceOf(Uint16Array);
    expect(Array.from(data.indices)).toEqual(QUAD.indices);
    expect(Array.from(data.normals.subarray(0, 3))).toEqual([0, 0, 1]);
    const given = meshDataFrom({ ...QUAD, normals: [0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 3, 4] });
    expect(Array.from(given.normals.subarray(9, 12)).map((v) => Math.round(v * 1e6) / 1e6)).toEqual([0, 0.6, 0.8]);
  });
  it('indices out of range fail instead of wrapping: 65538 with 4 vertices is not vertex 2, 2^32 + 5 not 5', () => {
    for (const bad of [4, 65538, 2 ** 32 + 5, 2 ** 32, -1, 1.5, Number.NaN]) {
      const indices = [0, 1, bad];
      expect(() => meshDataFrom({ positions: QUAD.positions, indices })).toThrow(PlanarMirrorError);
      expect(() => meshDataFrom({ positions: QUAD.positions, indices })).toThrow(`Mesh index ${bad} at 2 is not a vertex: indices are whole numbers from 0 to 3`);
    }
    expect(() => meshDataFrom({ positions: QUAD.positions, indices: [0, 1, '2' as unknown as number] })).toThrow(/Mesh index "2" at 2/);
  });
  it('refuses non-finite positions and non-finite or zero normals, naming the entry', () => {
    const positions = QUAD.positions.slice();
    positions[4] = Number.NaN;
    expect(() => meshDataFrom({ positions, indices: QUAD.indices })).toThrow('Mesh position 4 is NaN, not finite');
    positions[4] = 1e39;
    expect(() => meshDataFrom({ positions, indices: QUAD.indices })).toThrow('Mesh position 4 is 1e+39, not finite (as float32)');
    const normals = new Array(12).fill(1);
    normals[7] = Number.NaN;
    expect(() => meshDataFrom({ ...QUAD, normals })).toThrow('Mesh normal of vertex 2 is (1, NaN, 1)');
    expect(() => meshDataFrom({ ...QUAD, normals: new Array(12).fill(0) })).toThrow('Mesh normal of vertex 0 is (0, 0, 0)');
  });
  it('refuses what is not arrays', () => {
    expect(() => meshDataFrom(null as never)).toThrow(/Mesh takes \{ positions, indices, normals\? \}/);
    expect(() => meshDataFrom({ positions: 5 as never, indices: [] })).toThrow(/Mesh positions must be an array/);
    expect(() => meshDataFrom({ positions: QUAD.positions, indices: [0, 1] })).toThrow(/multiple of 3/);
  });
});

describe('object options and transforms', () => {
  it('refuses NaN positions, rotations and scales, zero scales, opacity out of 0..1', () => {
    const bad: [object, RegExp][] = [
      [{ position: [0, Number.NaN, 0] }, /position\[1\] is NaN/],
      [{ rotation: [0, 0, Number.POSITIVE_INFINITY] }, /rotation\[2\] is Infinity/],
      [{ scale: [1, 0, 1] }, /scale\[1\] is 0: a scale must not be zero/],
      [{ scale: [1, 1] }, /scale must be three numbers/],
      [{ opacity: 5 }, /opacity must be a number from 0 to 1, got 5/],
      [{ opacity: Number.NaN }, /opacity must be a number from 0 to 1, got NaN/],
      [{ metalness: 1.5 }, /metalness must be a number from 0 to 1, got 1.5/],
      [{ roughness: -0.1 }, /roughness must be a number from 0 to 1, got -0.1/],
      [{ roughness: Number.NaN }, /roughness must be a number from 0 to 1, got NaN/],
      [{ emissive: 3 }, /emissive must be/],
      [{ visible: 'no' }, /visible must be true or false/],
      [{ color: 5 }, /color must be/],
      [{ normalMap: 'bumps.png' }, /normalMap must be a Texture \(from loadTexture\), got "bumps.png"/],
      [{ occlusionMap: {} }, /occlusionMap must be a Texture/],
      [{ normalScale: Number.POSITIVE_INFINITY }, /normalScale must be a finite number/],
      [{ occlusionStrength: 2 }, /occlusionStrength must be a number from 0 to 1, got 2/],
      [{ emissiveIntensity: -1 }, /emissiveIntensity must be a number from 0/],
      [{ doubleSided: 1 }, /doubleSided must be true or false/],
      [{ unlit: 'yes' }, /unlit must be true or false/],
      [{ levelOfDetail: 'auto' }, /levelOfDetail must be true or false, got "auto"/],
    ];
    for (const [options, message] of bad) expect(() => checkMeshObjectOptions(options)).toThrow(message);
    expect(checkMeshObjectOptions({ position: [1, 2, 3], scale: [-1, 2, 0.5], opacity: 0.5 })).toEqual({ position: [1, 2, 3], scale: [-1, 2, 0.5], opacity: 0.5 });
    expect(new MeshObject(meshDataFrom(QUAD)).levelOfDetail).toBe(true);
    expect(new MeshObject(meshDataFrom(QUAD), { levelOfDetail: false }).levelOfDetail).toBe(false);
  });
  it('a transform made NaN at run time throws where the matrix is built; a zero scale draws as MIN_SCALE', () => {
    const object = new MeshObject(meshDataFrom(QUAD));
    object.position[1] = Number.NaN;
    expect(() => object.modelMatrix()).toThrow(/position \(0, NaN, 0\).* is not finite/);
    object.position[1] = 2;
    object.scale[1] = 0;
    const model = object.modelMatrix();
    expect(model[5]).toBeCloseTo(MIN_SCALE, 12);
    expect(Array.from(model).every(Number.isFinite)).toBe(true);
    expect(model[13]).toBe(2);
  });
});

describe('meshDataFrom: vertex colours', () => {
  const triangle = { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] };

  it('takes RGB or RGBA per vertex (sRGB) and stores linear RGBA', () => {
    const rgb = meshDataFrom({ ...triangle, colors: [1, 0, 0, 0, 1, 0, 0.5, 0.5, 0.5] });
    expect(Array.from(rgb.colors!.subarray(0, 8))).toEqual([1, 0, 0, 1, 0, 1, 0, 1]);
    // sRGB 0.5 is 0.214 in linear light.
    expect(rgb.colors![8]).toBeCloseTo(0.214, 3);
    expect(rgb.colors![11]).toBe(1);
    const rgba = meshDataFrom({ ...triangle, colors: [1, 1, 1, 0.25, 1, 1, 1, 0.5, 1, 1, 1, 1] });
    expect([rgba.colors![3], rgba.colors![7], rgba.colors![11]]).toEqual([0.25, 0.5, 1]);
    expect(meshDataFrom(triangle).colors).toBeUndefined();
  });

  it('refuses a count that is neither RGB nor RGBA per vertex, and channels outside 0..1', () => {
    expect(() => meshDataFrom({ ...triangle, colors: [1, 0, 0, 1, 0] })).toThrow(/Mesh colors \(5\) must be RGB or RGBA per vertex \(9 or 12 numbers\)/);
    expect(() => meshDataFrom({ ...triangle, colors: [1, 0, 0, 0, 2, 0, 0, 0, 0] })).toThrow(/Mesh color 4 is 2: each channel must be from 0 to 1/);
    expect(() => meshDataFrom({ ...triangle, colors: [Number.NaN, 0, 0, 0, 0, 0, 0, 0, 0] })).toThrow(/Mesh color 0 is NaN/);
  });
});
