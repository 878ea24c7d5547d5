import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { CLEARCOAT, physicalFeatures, SHEEN, SPECULAR, TRANSMISSION } from '../../src/programs/physical-features';
import { checkMeshObjectOptions } from '../../src/scene/mesh-object-options';
import { Sphere } from '../../src/scene/shapes';

// Which lit variant a material takes (a plain one: the shader without the extensions), and the
// built-in shapes' options for the extensions.

describe('physicalFeatures', () => {
  it("is 0 for a plain material and for a built-in object's defaults (the plain shader)", () => {
    expect(physicalFeatures({ color: [1, 1, 1], opacity: 1, metalness: 0, roughness: 0.5, emissive: [0, 0, 0] })).toBe(0);
    expect(physicalFeatures(new Sphere().material)).toBe(0);
    // The extensions' own defaults are the core material's.
    expect(physicalFeatures(new Sphere({ ior: 1.5, specular: 1, specularColor: '#ffffff', clearcoat: 0, transmission: 0, sheenColor: '#000000' }).material)).toBe(0);
  });

  it('takes each path only where its extension does something', () => {
    expect(physicalFeatures(new Sphere({ clearcoat: 0.5 }).material)).toBe(CLEARCOAT);
    expect(physicalFeatures(new Sphere({ sheenColor: '#101010' }).material)).toBe(SHEEN);
    expect(physicalFeatures(new Sphere({ ior: 1.2 }).material)).toBe(SPECULAR);
    expect(physicalFeatures(new Sphere({ specular: 0.5 }).material)).toBe(SPECULAR);
    expect(physicalFeatures(new Sphere({ specularColor: '#ff0000' }).material)).toBe(SPECULAR);
    // Transmission refracts by the IOR: it takes the specular path too.
    expect(physicalFeatures(new Sphere({ transmission: 1 }).material)).toBe(TRANSMISSION | SPECULAR);
    expect(physicalFeatures(new Sphere({ clearcoat: 1, sheenColor: '#ffffff', transmission: 0.5 }).material)).toBe(CLEARCOAT | SHEEN | SPECULAR | TRANSMISSION);
  });

  it('follows a live change of the material', () => {
    const sphere = new Sphere();
    sphere.material.clearcoat = 1;
    expect(physicalFeatures(sphere.material)).toBe(CLEARCOAT);
    sphere.material.clearcoat = 0;
    expect(physicalFeatures(sphere.material)).toBe(0);
  });
});

describe("the built-in shapes' extension options", () => {
  it('are kept, colours converted to linear', () => {
    const { material } = new Sphere({ clearcoat: 0.8, clearcoatRoughness: 0.1, sheenColor: '#ffffff', sheenRoughness: 0.3, ior: 1.4, specular: 0.6, transmission: 0.9, thickness: 0.2, attenuationColor: '#808080', attenuationDistance: 2 });
    expect([material.clearcoat, material.clearcoatRoughness, material.sheenRoughness, material.ior, material.specular, material.transmission, material.thickness, material.attenuationDistance])
      .toEqual([0.8, 0.1, 0.3, 1.4, 0.6, 0.9, 0.2, 2]);
    expect(Array.from(material.sheenColor)).toEqual([1, 1, 1]);
    expect(material.attenuationColor[0]).toBeCloseTo(0.2159, 3);
  });

  const refused: [Record<string, unknown>, RegExp][] = [
    [{ clearcoat: 1.5 }, /clearcoat must be a number from 0 to 1, got 1\.5/],
    [{ clearcoatRoughness: -0.1 }, /clearcoatRoughness must be a number from 0 to 1/],
    [{ sheenRoughness: '0.5' }, /sheenRoughness must be a number from 0 to 1, got "0\.5"/],
    [{ transmission: NaN }, /transmission must be a number from 0 to 1/],
    [{ specular: 2 }, /specular must be a number from 0 to 1/],
    [{ ior: 0.5 }, /ior must be a number from 1 to 10, got 0\.5/],
    [{ thickness: -1 }, /thickness must be a number from 0/],
    [{ attenuationDistance: 0 }, /attenuationDistance must be a number above 0 \(Infinity: no absorption\), got 0/],
    [{ sheenColor: 'nope' }, /sheenColor/],
    [{ attenuationColor: [2, 0, 0] }, /attenuationColor/],
  ];
  it.each(refused)('refuses %j, naming it', (options, message) => {
    expect(() => checkMeshObjectOptions(options)).toThrow(PlanarMirrorError);
    expect(() => checkMeshObjectOptions(options)).toThrow(message);
  });

  it('takes attenuationDistance Infinity (no absorption)', () => {
    expect(new Sphere({ attenuationDistance: Infinity }).material.attenuationDistance).toBe(Infinity);
  });
});
