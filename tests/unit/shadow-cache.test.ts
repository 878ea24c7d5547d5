import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { ShadowCache } from '../../src/render/shadow-cache';
import { MeshObject } from '../../src/scene/mesh-object';
import type { SceneObject } from '../../src/scene/scene-object';

const triangle = { positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), indices: new Uint16Array([0, 1, 2]) };
const light = mat4.ortho(mat4.create(), -5, 5, -5, 5, 1, 20);

describe('ShadowCache', () => {
  it('draws the first time, then not until a caster moves', () => {
    const cache = new ShadowCache();
    const a = new MeshObject(triangle);
    const objects = [a];
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
    a.position[1] = 0.5;
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
    a.rotation[0] = 1;
    expect(cache.record(light, objects)).toBe(true);
    a.scale[2] = 2;
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
  });

  it('draws when the light moves, or after invalidate', () => {
    const cache = new ShadowCache();
    const objects = [new MeshObject(triangle)];
    cache.record(light, objects);
    const moved = mat4.translate(mat4.create(), light, [0.1, 0, 0]);
    expect(cache.record(moved, objects)).toBe(true);
    expect(cache.record(moved, objects)).toBe(false);
    cache.invalidate();
    expect(cache.record(moved, objects)).toBe(true);
  });

  it('draws when casters come, go, hide or stop casting', () => {
    const cache = new ShadowCache();
    const a = new MeshObject(triangle);
    const b = new MeshObject(triangle);
    const objects: SceneObject[] = [a];
    cache.record(light, objects);
    objects.push(b);
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
    b.castsShadow = false;
    expect(cache.record(light, objects)).toBe(true);
    b.castsShadow = true;
    expect(cache.record(light, objects)).toBe(true);
    a.visible = false;
    expect(cache.record(light, objects)).toBe(true);
    a.visible = true;
    expect(cache.record(light, objects)).toBe(true);
    // Same transforms, other order: a different map is not possible, but identity is what it keeps.
    objects.reverse();
    expect(cache.record(light, objects)).toBe(true);
    objects.pop();
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
  });

  it('always draws with a caster it cannot see into', () => {
    const cache = new ShadowCache();
    const custom: SceneObject = { visible: true, castsShadow: true, getBoundingSphere: (out: vec4) => (vec4.set(out, 0, 0, 0, 1), true), draw: () => {} };
    const objects = [new MeshObject(triangle), custom];
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(true);
    custom.castsShadow = false;
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
  });

  it('keeps up with more casters than its first storage holds', () => {
    const cache = new ShadowCache();
    const objects = Array.from({ length: 12 }, (_, i) => new MeshObject(triangle, { position: [i, 0, 0] }));
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
    objects[11].position[2] = 3;
    expect(cache.record(light, objects)).toBe(true);
    expect(cache.record(light, objects)).toBe(false);
  });
});
