import { mat3, mat4, vec3, vec4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createBoxGeometry } from '../../src/geometry/box';
import { mergeMeshes } from '../../src/geometry/merge-meshes';
import type { MeshData } from '../../src/geometry/mesh-data';
import { createSphereGeometry } from '../../src/geometry/sphere';
import type { DrawContext, PassKind } from '../../src/scene/draw-context';
import { InstancedMesh } from '../../src/scene/instanced-mesh';
import type { MeshMaterial } from '../../src/scene/material';
import { materialKey } from '../../src/scene/material-key';
import { MeshObject } from '../../src/scene/mesh-object';
import { StaticBatch } from '../../src/scene/static-batch';
import { Texture } from '../../src/scene/texture';

/** The face normal of triangle `t` from its winding (counter-clockwise front). */
function faceNormal(mesh: MeshData, t: number): vec3 {
  const p = (i: number) => vec3.fromValues(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
  const a = p(mesh.indices[3 * t]), b = p(mesh.indices[3 * t + 1]), c = p(mesh.indices[3 * t + 2]);
  const n = vec3.cross(vec3.create(), vec3.sub(vec3.create(), b, a), vec3.sub(vec3.create(), c, a));
  return vec3.normalize(n, n);
}

describe('mergeMeshes', () => {
  const box = createBoxGeometry(1, 2, 3);
  const turned = mat4.create();
  mat4.translate(turned, turned, [4, -1, 2]);
  mat4.rotateY(turned, turned, 0.6);
  mat4.scale(turned, turned, [2, 0.5, 1.5]);
  const mirrored = mat4.fromScaling(mat4.create(), [-1, 1, 1]);

  it('places positions by each model matrix and offsets the second mesh\'s indices', () => {
    const merged = mergeMeshes([{ mesh: box, model: mat4.create() }, { mesh: box, model: turned }]);
    const n = box.positions.length / 3;
    expect(merged.positions.length).toBe(6 * n);
    expect(merged.indices.length).toBe(2 * box.indices.length);
    for (let v = 0; v < n; v++) {
      const local = vec3.fromValues(box.positions[3 * v], box.positions[3 * v + 1], box.positions[3 * v + 2]);
      const world = vec3.transformMat4(vec3.create(), local, turned);
      for (let k = 0; k < 3; k++) expect(merged.positions[3 * (n + v) + k]).toBeCloseTo(world[k], 5);
      for (let k = 0; k < 3; k++) expect(merged.positions[3 * v + k]).toBe(box.positions[3 * v + k]);
    }
    expect(Math.min(...merged.indices.subarray(box.indices.length))).toBe(n);
    expect(box.positions[0]).toBe(createBoxGeometry(1, 2, 3).positions[0]); // inputs not modified
  });

  it('turns normals by the inverse transpose, unit length, agreeing with each face\'s winding', () => {
    const normalMatrix = mat3.normalFromMat4(mat3.create(), turned);
    const merged = mergeMeshes([{ mesh: box, model: turned }]);
    for (let v = 0; v < box.normals.length / 3; v++) {
      const expected = vec3.transformMat3(vec3.create(), [box.normals[3 * v], box.normals[3 * v + 1], box.normals[3 * v + 2]], normalMatrix);
      vec3.normalize(expected, expected);
      for (let k = 0; k < 3; k++) expect(merged.normals[3 * v + k]).toBeCloseTo(expected[k], 5);
    }
    for (let t = 0; t < merged.indices.length / 3; t++) {
      const vertex = merged.indices[3 * t];
      const n = [merged.normals[3 * vertex], merged.normals[3 * vertex + 1], merged.normals[3 * vertex + 2]] as const;
      expect(vec3.dot(faceNormal(merged, t), n)).toBeGreaterThan(0.99);
    }
  });

  it('turns the triangles over under a mirroring matrix, as a draw with the matrix turns its winding', () => {
    const merged = mergeMeshes([{ mesh: box, model: mirrored }, { mesh: box, model: turned }]);
    const n = box.positions.length / 3;
    for (let i = 0; i < box.indices.length; i += 3) {
      expect([merged.indices[i], merged.indices[i + 1], merged.indices[i + 2]]).toEqual([box.indices[i], box.indices[i + 2], box.indices[i + 1]]);
    }
    // The unmirrored one keeps its winding.
    expect(Array.from(merged.indices.subarray(box.indices.length))).toEqual(Array.from(box.indices, (i) => i + n));
    expect(merged.positions[0]).toBe(-box.positions[0]);
    // Turned over, each face's winding agrees with its (mirrored) outward normal again.
    for (let t = 0; t < box.indices.length / 3; t++) {
      const vertex = merged.indices[3 * t];
      const normal = [merged.normals[3 * vertex], merged.normals[3 * vertex + 1], merged.normals[3 * vertex + 2]] as const;
      expect(vec3.dot(faceNormal(merged, t), normal)).toBeGreaterThan(0.99);
    }
  });

  it('keeps an optional array only when every mesh has it; tangents turned, their handedness kept', () => {
    const withTangents: MeshData = { ...box, tangents: new Float32Array((box.positions.length / 3) * 4).fill(1) };
    const both = mergeMeshes([{ mesh: withTangents, model: mirrored }]);
    expect(both.uvs?.length).toBe(box.uvs?.length);
    expect(both.tangents?.[3]).toBe(1);
    expect(both.tangents?.[0]).toBeCloseTo(-1 / Math.sqrt(3), 5);
    const mixed = mergeMeshes([{ mesh: withTangents, model: turned }, { mesh: box, model: turned }]);
    expect(mixed.tangents).toBeUndefined();
  });

  it('uses 32-bit indices past 65,535 vertices', () => {
    const sphere = createSphereGeometry(1, 64, 32);
    const copies = Math.ceil(70_000 / (sphere.positions.length / 3));
    const merged = mergeMeshes(Array.from({ length: copies }, () => ({ mesh: sphere, model: mat4.create() })));
    expect(merged.indices).toBeInstanceOf(Uint32Array);
    expect(Array.from(merged.indices).reduce((m, i) => Math.max(m, i), 0)).toBe(merged.positions.length / 3 - 1);
  });
});

describe('materialKey', () => {
  it('is equal for equal values in different objects and differs for any field or texture', () => {
    const a = new MeshObject(createBoxGeometry(1, 1, 1), { color: '#336699', metalness: 0.5 });
    const b = new MeshObject(createBoxGeometry(1, 1, 1), { color: '#336699', metalness: 0.5 });
    expect(materialKey(a.material)).toBe(materialKey(b.material));
    b.material.roughness = 0.25;
    expect(materialKey(a.material)).not.toBe(materialKey(b.material));
    const image = { width: 1, height: 1, data: new Uint8Array(4) };
    const t1 = new Texture(image as never), t2 = new Texture(image as never);
    const c = { ...a.material, map: t1 }, d = { ...a.material, map: t2 };
    expect(materialKey(c)).not.toBe(materialKey(d));
    expect(materialKey(c)).toBe(materialKey({ ...a.material, map: t1 }));
  });
});

/** A context that records what a batch draws and culls against a box of space. */
class RecordingContext {
  pass: PassKind = 'color';
  /** Each draw, with the index runs it drew (the whole index array for a drawMesh). */
  draws: { mesh: MeshData; model: ReadonlyMat4; material: MeshMaterial; runs: [number, number][] }[] = [];
  keep: (center: ReadonlyVec3, radius: number) => boolean = () => true;
  /** Whether a sphere is wholly in view; by default only when every sphere is kept. */
  inside: (center: ReadonlyVec3, radius: number) => boolean = () => false;
  sphereVisible(center: ReadonlyVec3, radius: number): boolean {
    return this.keep(center, radius);
  }
  sphereInside(center: ReadonlyVec3, radius: number): boolean {
    return this.inside(center, radius);
  }
  drawMesh(mesh: MeshData, model: ReadonlyMat4, material: MeshMaterial): void {
    this.draws.push({ mesh, model, material, runs: [[0, mesh.indices.length]] });
  }
  drawMeshRanges(mesh: MeshData, model: ReadonlyMat4, material: MeshMaterial, counts: Int32Array, offsets: Int32Array, rangeCount: number): void {
    const runs: [number, number][] = [];
    for (let k = 0; k < rangeCount; k++) runs.push([offsets[k] / mesh.indices.BYTES_PER_ELEMENT, counts[k]]);
    this.draws.push({ mesh, model, material, runs });
  }
  /** The triangles drawn, as [x of its first vertex] per triangle. */
  drawnTriangles(): number[] {
    const xs: number[] = [];
    for (const d of this.draws) {
      for (const [first, count] of d.runs) {
        for (let i = first; i < first + count; i += 3) xs.push(d.mesh.positions[3 * d.mesh.indices[i]]);
      }
    }
    return xs;
  }
}

describe('StaticBatch', () => {
  const box = createBoxGeometry(0.5, 0.5, 0.5);
  const grid = (colors: string[], count: number) =>
    Array.from({ length: count }, (_, i) => new MeshObject(box, { position: [i - count / 2 + 0.5, 0, 0], color: colors[i % colors.length] }));

  it('draws one merged mesh a material when each fits, with every triangle once', () => {
    const objects = grid(['#ff0000', '#00ff00', '#0000ff'], 30);
    const batch = new StaticBatch(objects);
    expect(batch.pieceCount).toBe(3);
    const context = new RecordingContext();
    context.keep = () => true;
    batch.draw(context as unknown as DrawContext);
    expect(context.draws.length).toBe(3);
    const triangles = context.draws.reduce((sum, d) => sum + d.mesh.indices.length / 3, 0);
    expect(triangles).toBe(30 * (box.indices.length / 3));
    for (const d of context.draws) expect(Array.from(d.model)).toEqual(Array.from(mat4.create()));
    const colours = new Set(context.draws.map((d) => Array.from(d.material.color).join()));
    expect(colours.size).toBe(3);
  });

  it('splits a material into compact pieces of at most maxTriangles, culled one by one', () => {
    const objects = grid(['#ff0000'], 32);
    const batch = new StaticBatch(objects, { maxTriangles: 8 * (box.indices.length / 3) });
    expect(batch.pieceCount).toBe(4);
    const context = new RecordingContext();
    context.keep = (center, radius) => center[0] - radius > 0; // only pieces wholly at x > 0
    batch.draw(context as unknown as DrawContext);
    expect(context.draws.length).toBe(2);
    for (const d of context.draws) for (let i = 0; i < d.mesh.positions.length; i += 3) expect(d.mesh.positions[i]).toBeGreaterThan(0);
    const bounds = vec4.create();
    expect(batch.getBoundingSphere(bounds)).toBe(true);
    // The batch's sphere holds every vertex of every piece.
    context.keep = () => true;
    context.draws = [];
    batch.draw(context as unknown as DrawContext);
    for (const d of context.draws) {
      for (let i = 0; i < d.mesh.positions.length; i += 3) {
        const p = d.mesh.positions;
        expect(Math.hypot(p[i] - bounds[0], p[i + 1] - bounds[1], p[i + 2] - bounds[2])).toBeLessThanOrEqual(bounds[3] + 1e-5);
      }
    }
  });

  it('draws a partly visible piece as the runs of its members in view, neighbours joined', () => {
    const objects = grid(['#ff0000'], 16); // x = -7.5 … 7.5, one box each
    const batch = new StaticBatch(objects);
    expect(batch.pieceCount).toBe(1);
    const perBox = box.indices.length;
    const context = new RecordingContext();
    // The piece straddles x = 0 (kept, not inside); members: only those wholly at x > 2 or x < -5.
    context.keep = (center, radius) => radius > 2 || center[0] - radius > 2 || center[0] + radius < -5;
    batch.draw(context as unknown as DrawContext);
    expect(context.draws.length).toBe(1);
    const xs = context.drawnTriangles();
    expect(xs.length).toBe((6 + 3) * (perBox / 3)); // centres 2.5 … 7.5 and -7.5 … -5.5
    for (const x of xs) expect(x > 2 || x < -5).toBe(true);
    // Members are merged in space order: the kept ones on each side form one run each.
    expect(context.draws[0].runs.length).toBe(2);
    // Wholly inside: one plain draw of the whole piece, no member tested.
    let tested = 0;
    context.draws = [];
    context.keep = () => (tested++, true);
    context.inside = () => true;
    batch.draw(context as unknown as DrawContext);
    expect(tested).toBe(1);
    expect(context.draws[0].runs).toEqual([[0, 16 * perBox]]);
    // Every member in view but the piece not wholly inside: still one plain draw.
    context.draws = [];
    context.inside = () => false;
    batch.draw(context as unknown as DrawContext);
    expect(context.draws[0].runs).toEqual([[0, 16 * perBox]]);
    // No member in view: nothing drawn.
    context.draws = [];
    context.keep = (_, radius) => radius > 2;
    batch.draw(context as unknown as DrawContext);
    expect(context.draws).toEqual([]);
  });

  it('keeps non-casters out of the shadow pass, hidden objects out, and is not changed by later edits', () => {
    const objects = grid(['#ff0000'], 4);
    objects[0].castsShadow = false;
    objects[1].visible = false;
    const batch = new StaticBatch(objects);
    objects[2].position[1] = 50;
    objects[2].setColor('#000000');
    const context = new RecordingContext();
    context.keep = () => true;
    context.pass = 'shadow';
    batch.draw(context as unknown as DrawContext);
    expect(context.draws.length).toBe(1);
    expect(context.draws[0].mesh.indices.length / 3).toBe(2 * (box.indices.length / 3));
    expect(Math.max(...context.draws[0].mesh.positions.filter((_, i) => i % 3 === 1))).toBeLessThan(1);
    expect(context.draws[0].material.color[0]).toBe(1);
    expect(batch.drawVersion()).toBe(0);
  });

  it('refuses see-through objects and instanced meshes, naming the object', () => {
    const clear = new MeshObject(box, { opacity: 0.5 });
    expect(() => new StaticBatch([new MeshObject(box), clear])).toThrow(/object 1 has alphaMode 'blend'/);
    const instanced = new InstancedMesh(box, new Float32Array(mat4.create()));
    expect(() => new StaticBatch([instanced])).toThrow(/object 0 is an InstancedMesh/);
    expect(() => new StaticBatch([], { maxTriangles: 0 })).toThrow(/maxTriangles/);
  });
});
