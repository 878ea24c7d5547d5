import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { CopyGroups } from '../../src/render/copy-groups';
import { MaterialClasses } from '../../src/render/material-classes';
import { isPerCopyField, PER_COPY_FIELDS, packMetalRough, unpackMetalRough, writeCopyRow } from '../../src/render/copy-material';
import { gathers } from '../../src/render/copy-table';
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

  it('writes a copy\'s row: its matrix\'s upper three rows, and its colour and packed metalness and roughness in the fourth; says when it changed', () => {
    const object = new MeshObject(box, { color: '#ff0000', metalness: 1, roughness: 0.5, position: [1, 2, 3] });
    const rows = new Float32Array(32);
    expect(writeCopyRow(rows, 16, object.modelMatrix(), object.material)).toBe(true);
    expect([rows[19], rows[23], rows[27]]).toEqual([1, 0, 0]);
    expect(unpackMetalRough(rows[31])).toEqual([1, 2048 / 4095]);
    expect([rows[16], rows[21], rows[26], rows[28], rows[29], rows[30]]).toEqual([1, 1, 1, 1, 2, 3]);
    expect(Array.from(rows.subarray(0, 16))).toEqual(new Array(16).fill(0));
    // Written again unchanged: no change (the table uploads nothing for it).
    expect(writeCopyRow(rows, 16, object.modelMatrix(), object.material)).toBe(false);
    object.position[0] = 1.5;
    expect(writeCopyRow(rows, 16, object.modelMatrix(), object.material)).toBe(true);
    expect(rows[28]).toBe(1.5);
    object.material.roughness = 0.25;
    expect(writeCopyRow(rows, 16, object.modelMatrix(), object.material)).toBe(true);
    expect(unpackMetalRough(rows[31])[1]).toBeCloseTo(0.25, 3);
    (object.material.color as Float32Array)[2] = 0.5;
    expect(writeCopyRow(rows, 16, object.modelMatrix(), object.material)).toBe(true);
    expect(rows[27]).toBe(0.5);
  });

  it('gathers opaque and masked materials by affine, unmirrored matrices only', () => {
    const plain = new MeshObject(box);
    expect(gathers(plain.material, plain.modelMatrix())).toBe(true);
    expect(gathers({ ...plain.material, alphaMode: 'mask' }, plain.modelMatrix())).toBe(true);
    expect(gathers({ ...plain.material, alphaMode: 'blend' }, plain.modelMatrix())).toBe(false);
    expect(gathers({ ...plain.material, transmission: 0.5 }, plain.modelMatrix())).toBe(false);
    const mirrored = new MeshObject(box, { scale: [-1, 1, 1] });
    expect(gathers(mirrored.material, mirrored.modelMatrix())).toBe(false);
    const projective = mat4.create();
    projective[11] = -1;
    expect(gathers(plain.material, projective)).toBe(false);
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
  it('lists groups class by class, packs the slots of groups of two or more, and empties', () => {
    const classes = new MaterialClasses();
    classes.beginFrame();
    const groups = new CopyGroups();
    const other = createBoxGeometry(2, 1, 1);
    // Plain on the box, glowing on the box, plain on the other box, plain on the box, glowing on the box.
    const made: [typeof box, string][] = [[box, '#000000'], [box, '#400000'], [other, '#000000'], [box, '#000000'], [box, '#400000']];
    const objects = made.map(([geometry, emissive], i) => new MeshObject(geometry, { emissive, position: [i, 0, 0] }));
    objects.forEach((object, slot) => groups.add(slot, object.geometry, classes.classOf(object.material)));
    expect(groups.pending).toBe(5);
    // Both plain groups first (the class met first), then the glowing one.
    expect(groups.pack()).toBe(4);
    expect(groups.length).toBe(3);
    expect([0, 1, 2].map((i) => [groups.group(i).data === box, groups.group(i).count])).toEqual([[true, 2], [false, 1], [true, 2]]);
    // The plain box's slots (0 and 3), then the glowing box's (1 and 4); the lone one is not packed.
    expect(Array.from(groups.packed.subarray(0, 4))).toEqual([0, 3, 1, 4]);
    groups.clear();
    expect(groups.pending).toBe(0);
    expect(groups.pack()).toBe(0);
    // The next pass: the same slots go to the same groups; a slot drawing another level goes to that geometry's group.
    objects.forEach((object, slot) => groups.add(slot, slot === 3 ? other : object.geometry, classes.classOf(object.material)));
    expect(groups.pack()).toBe(4);
    expect([0, 1, 2].map((i) => [groups.group(i).data === box, groups.group(i).count])).toEqual([[true, 1], [false, 2], [true, 2]]);
    expect(Array.from(groups.packed.subarray(0, 4))).toEqual([2, 3, 1, 4]);
    groups.clear();
    // A group grows past its first storage.
    for (let i = 0; i < 40; i++) groups.add(i, box, classes.classOf(objects[0].material));
    expect(groups.pack()).toBe(40);
    expect(groups.length).toBe(1);
    expect(groups.packed[39]).toBe(39);
  });
});
