import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { CopyGroups } from '../../src/render/copy-groups';
import { MaterialClasses } from '../../src/render/material-classes';
import { isPerCopyField, PER_COPY_FIELDS, packMetalRough, unpackMetalRough, writeCopyMaterial } from '../../src/render/copy-material';
import { MeshObject } from '../../src/scene/mesh-object';
import { createBoxGeometry } from '../../src/geometry/box';
import type { Texture } from '../../src/scene/texture';

const box = createBoxGeometry(1, 1, 1);

describe('material classes (gathered draws)', () => {
  it('puts equal materials of different objects in one class, and a different field in another', () => {
    const classes = new MaterialClasses();
    classes.beginFrame();
    const a = new MeshObject(box, { color: '#d04030', emissive: '#101010' });
    const b = new MeshObject(box, { color: '#d04030', emissive: '#101010' });
    const c = new MeshObject(box, { color: '#d04030', emissive: '#101011' });
    const d = new MeshObject(box, { color: '#d04030', emissive: '#101010', alphaMode: 'mask' });
    expect(classes.classOf(b.material)).toBe(classes.classOf(a.material));
    expect(classes.classOf(c.material)).not.toBe(classes.classOf(a.material));
    expect(classes.classOf(d.material)).not.toBe(classes.classOf(a.material));
  });

  it('leaves colour, metalness and roughness to the copies: materials differing only there are one class', () => {
    const classes = new MaterialClasses();
    classes.beginFrame();
    const a = new MeshObject(box, { color: '#d04030', metalness: 0, roughness: 0.4 });
    const b = new MeshObject(box, { color: '#30a050', metalness: 1, roughness: 0.9 });
    expect(classes.classOf(b.material)).toBe(classes.classOf(a.material));
    expect(PER_COPY_FIELDS).toEqual(new Set(['color', 'metalness', 'roughness']));
    for (const name of ['color', 'metalness', 'roughness', 'emissive', 'opacity', 'map']) expect(isPerCopyField(name)).toBe(PER_COPY_FIELDS.has(name));
  });

  it('packs metalness and roughness into one float exactly, 12 bits each', () => {
    for (const [m, r] of [[0, 0], [1, 1], [0.5, 0.4], [0.25, 0.045], [1, 0]]) {
      const packed = packMetalRough(m, r);
      // Exactly representable in a 32-bit float (the shader reads it from a float attribute).
      expect(Math.fround(packed)).toBe(packed);
      const [um, ur] = unpackMetalRough(Math.fround(packed));
      expect(Math.abs(um - m)).toBeLessThanOrEqual(0.5 / 4095);
      expect(Math.abs(ur - r)).toBeLessThanOrEqual(0.5 / 4095);
    }
    expect(packMetalRough(-1, 2)).toBe(packMetalRough(0, 1));
  });

  it('writes a copy\'s colour and packed metalness and roughness into its matrix\'s fourth row', () => {
    const object = new MeshObject(box, { color: '#ff0000', metalness: 1, roughness: 0.5, position: [1, 2, 3] });
    const matrices = new Float32Array(32);
    writeCopyMaterial(matrices, 16, object.material);
    expect([matrices[19], matrices[23], matrices[27]]).toEqual([1, 0, 0]);
    expect(unpackMetalRough(matrices[31])).toEqual([1, 2048 / 4095]);
    expect(Array.from(matrices.subarray(0, 16))).toEqual(new Array(16).fill(0));
  });

  it('moves a material edited in place to its new class on the next frame, without changing the old class', () => {
    const classes = new MaterialClasses();
    classes.beginFrame();
    const a = new MeshObject(box, { emissive: '#200000' });
    const b = new MeshObject(box, { emissive: '#200000' });
    const green = new MeshObject(box, { emissive: '#002000' });
    const red = classes.classOf(a.material);
    (a.material.emissive as Float32Array).set(green.material.emissive);
    // Within the frame the class stays (each material is compared once a frame)...
    expect(classes.classOf(a.material)).toBe(red);
    classes.beginFrame();
    // ...and on the next one it is the green one's, while b keeps the red class.
    expect(classes.classOf(a.material)).toBe(classes.classOf(green.material));
    expect(classes.classOf(b.material)).toBe(red);
    expect(red.snapshot.emissive).toEqual(Array.from(b.material.emissive));
  });

  it('names textures by identity and counts fields: an extra field or another texture object is another class', () => {
    const classes = new MaterialClasses();
    classes.beginFrame();
    const texture = { image: null } as unknown as Texture;
    const other = { image: null } as unknown as Texture;
    const base = new MeshObject(box).material;
    const a = { ...base, map: texture };
    const b = { ...base, color: Float32Array.from(base.color), map: texture };
    const c = { ...base, map: other };
    const d = { ...base, map: texture, extraField: 1 };
    expect(classes.classOf(b)).toBe(classes.classOf(a));
    expect(classes.classOf(c)).not.toBe(classes.classOf(a));
    expect(classes.classOf(d)).not.toBe(classes.classOf(a));
  });
});

describe('copy groups', () => {
  it('lists groups class by class, packs the matrices of groups of two or more, and empties', () => {
    const classes = new MaterialClasses();
    classes.beginFrame();
    const groups = new CopyGroups();
    const other = createBoxGeometry(2, 1, 1);
    // Plain on the box, glowing on the box, plain on the other box, plain on the box, glowing on the box.
    const made: [typeof box, string][] = [[box, '#000000'], [box, '#400000'], [other, '#000000'], [box, '#000000'], [box, '#400000']];
    const objects = made.map(([geometry, emissive], i) => new MeshObject(geometry, { emissive, position: [i, 0, 0] }));
    for (const object of objects) groups.add(object, object.geometry, object.material, classes.classOf(object.material), object.modelMatrix(), false);
    expect(groups.pending).toBe(5);
    // Both plain groups first (the class met first), then the glowing one.
    expect(groups.pack()).toBe(64);
    expect(groups.length).toBe(3);
    expect([0, 1, 2].map((i) => [groups.group(i).data === box, groups.group(i).count])).toEqual([[true, 2], [false, 1], [true, 2]]);
    // The plain box's copies (translations 0 and 3), then the glowing box's (1 and 4); the lone one is not packed.
    expect([0, 1, 2, 3].map((k) => groups.packed[k * 16 + 12])).toEqual([0, 3, 1, 4]);
    groups.clear();
    expect(groups.pending).toBe(0);
    expect(groups.group(0).objects[0]).toBeNull();
    // A group grows past its first storage.
    const many = mat4.create();
    for (let i = 0; i < 40; i++) groups.add(objects[0], box, objects[0].material, classes.classOf(objects[0].material), mat4.fromTranslation(many, [i, 0, 0]), true);
    expect(groups.pack()).toBe(40 * 16);
    expect(groups.length).toBe(1);
    expect(groups.packed[39 * 16 + 12]).toBe(39);
    // A colour pass's copies carry their material in the fourth row: #c8a060 (the default) in linear red.
    expect(groups.packed[39 * 16 + 3]).toBeCloseTo(objects[0].material.color[0], 6);
  });
});
