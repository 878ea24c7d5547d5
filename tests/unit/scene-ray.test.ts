import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createBoxGeometry } from '../../src/geometry/box';
import { createRayHit } from '../../src/math/ray-mesh';
import { InstancedMesh } from '../../src/scene/instanced-mesh';
import { MeshObject } from '../../src/scene/mesh-object';
import type { SceneObject } from '../../src/scene/scene-object';
import { rayMeshObjects } from '../../src/scene/scene-ray';

const box = createBoxGeometry(1, 1, 1);
const origin = vec3.fromValues(0, 0, 5);
const down = vec3.fromValues(0, 0, -10); // to z = -5 at t = 1

describe('rayMeshObjects', () => {
  it('meets the nearest visible mesh, placed by its model matrix', () => {
    const near = new MeshObject(box, { position: [0, 0, 1] }); // front face at z = 1.5
    const far = new MeshObject(box, { position: [0, 0, -2] });
    const hit = createRayHit();
    hit.t = 1;
    expect(rayMeshObjects(hit, [far, near], origin, down)).toBe(true);
    expect(hit.t).toBeCloseTo(0.35, 6); // 5 - 1.5 = 3.5 of 10
    expect(Array.from(hit.point)).toEqual([0, 0, expect.closeTo(1.5, 6)]);
    expect(Array.from(hit.normal).map((x) => Math.round(x))).toEqual([0, 0, 1]);
    // Moved, scaled: the matrix places the triangles.
    near.position[2] = -1;
    near.scale[2] = 2; // front face at z = 0
    hit.t = 1;
    rayMeshObjects(hit, [far, near], origin, down);
    expect(hit.t).toBeCloseTo(0.5, 6);
  });

  it('stops at hit.t, and leaves out hidden objects, instanced copies and other objects', () => {
    const hidden = new MeshObject(box, { position: [0, 0, 1] });
    hidden.visible = false;
    const instanced = new InstancedMesh(box, new Float32Array(mat4.create()));
    const custom: SceneObject = { visible: true, castsShadow: false, draw: () => {}, getBoundingSphere: () => false } as unknown as SceneObject;
    const hit = createRayHit();
    hit.t = 1;
    expect(rayMeshObjects(hit, [hidden, instanced, custom], origin, down)).toBe(false);
    expect(hit.t).toBe(1);
    // A mesh beyond where the search stops (the hotspot's point) does not hide it.
    const behind = new MeshObject(box, { position: [0, 0, -2] });
    hit.t = 0.5; // up to z = 0
    expect(rayMeshObjects(hit, [behind], origin, down)).toBe(false);
  });

  it('skips a mesh the ray passes by, and meets one whose sphere it only grazes only if it meets a triangle', () => {
    const aside = new MeshObject(box, { position: [3, 0, 0] });
    const hit = createRayHit();
    hit.t = 1;
    expect(rayMeshObjects(hit, [aside], origin, down)).toBe(false);
    // Inside the bounding sphere (radius sqrt(3)/2 = 0.87) but outside the box's half-width 0.5.
    const grazed = new MeshObject(box, { position: [0.7, 0, 0] });
    expect(rayMeshObjects(hit, [grazed], origin, down)).toBe(false);
    const met = new MeshObject(box, { position: [0.4, 0, 0] });
    expect(rayMeshObjects(hit, [met], origin, down)).toBe(true);
  });
});
