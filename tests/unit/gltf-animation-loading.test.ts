import { readFileSync } from 'node:fs';
import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { loadGLTF } from '../../src/loaders/gltf/load-gltf';
import type { GLTFModel } from '../../src/loaders/gltf/gltf-model';
import { expectNear } from './helpers/near';

// loadGLTF on the animated fixtures (scripts/make-animated-models.mjs), in Node: the clips, skins
// and morph targets as read, the pose a time gives, the bounds over the clips, and the bad
// animations left out with their reasons.

const root = new URL('../../', import.meta.url);
const load = (path: string): Promise<GLTFModel> => {
  const bytes = new Uint8Array(readFileSync(new URL(path, root)));
  return loadGLTF(new File([bytes as BlobPart], path.split('/').pop()!));
};

/** Where a skinned part's vertex `v` goes in the model's current pose (CPU skinning, as the shader does it). */
function skinnedVertex(model: GLTFModel, partIndex: number, v: number): vec3 {
  const part = model.parts[partIndex];
  const { positions, joints, weights } = part.mesh;
  const matrices = part.deformation!.jointMatrices!;
  const out = vec3.create();
  const p = vec3.fromValues(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
  for (let k = 0; k < 4; k++) {
    const w = weights![4 * v + k];
    if (w === 0) continue;
    const m = matrices.subarray(16 * joints![4 * v + k], 16 * joints![4 * v + k] + 16) as unknown as mat4;
    const moved = vec3.transformMat4(vec3.create(), p, m);
    vec3.scaleAndAdd(out, out, moved, w);
  }
  return out;
}

/** Makes the model sync its parts' joint matrices and weights to its pose (what a draw does first). */
function sync(model: GLTFModel): void {
  model.draw({ drawMesh: () => {} } as never);
}

describe('the bent bar: two joints, "Bend" turning the upper one 90° about +Z', () => {
  it('reads the skin, its weights (normalised, bytes to 16-bit joints) and the clip', async () => {
    const model = await load('public/models/bent-bar.glb');
    expect(model.animations.map((clip) => [clip.name, clip.duration])).toEqual([['Bend', 1]]);
    expect(model.problems).toEqual([]);
    expect(model.skins.length).toBe(1);
    expect(model.skins[0].jointCount).toBe(2);
    const [part] = model.parts;
    expect(part.skin).toBe(0);
    expect(part.mesh.joints).toBeInstanceOf(Uint16Array);
    for (let v = 0; v < part.mesh.positions.length / 3; v++) {
      const w = part.mesh.weights!;
      expect(w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3]).toBeCloseTo(1, 6);
    }
  });

  it('the rest pose leaves the bar straight; at 1 s its top is turned to -X about the upper joint', async () => {
    const model = await load('public/models/bent-bar.glb');
    const mesh = model.parts[0].mesh;
    const top = [...Array(mesh.positions.length / 3).keys()].find((v) => mesh.positions[3 * v + 1] === 2 && mesh.positions[3 * v] > 0 && mesh.positions[3 * v + 2] > 0)!;
    sync(model);
    expectNear([...skinnedVertex(model, 0, top)], [0.15, 2, 0.15]);
    model.pose('Bend', 1);
    sync(model);
    // (0.15, 2, 0.15) is (0.15, 1, 0.15) from the joint at (0, 1, 0); a quarter turn about +Z takes it to (-1, 0.15, 0.15).
    expectNear([...skinnedVertex(model, 0, top)], [-1, 1.15, 0.15]);
    model.pose('Bend', 0.5);
    sync(model);
    const half = Math.PI / 4;
    expectNear([...skinnedVertex(model, 0, top)], [0.15 * Math.cos(half) - Math.sin(half), 1 + 0.15 * Math.sin(half) + Math.cos(half), 0.15]);
  });

  it('its bounds: the rest pose straight, the motion bounds holding the bent pose', async () => {
    const model = await load('public/models/bent-bar.glb');
    expect(model.localBounds.max[1]).toBeGreaterThanOrEqual(2 - 1e-6);
    expect(model.localBounds.min[0]).toBeGreaterThanOrEqual(-0.3);
    // Bent, the upper half reaches x = -1 and no higher than y = 1.15 (its joint boxes are looser).
    expect(model.motionBounds.min[0]).toBeLessThanOrEqual(-1 + 1e-6);
    expect(model.motionBounds.max[1]).toBeGreaterThanOrEqual(2 - 1e-6);
    model.pose('Bend', 1);
    const bent = model.worldBounds();
    expect(bent.min[0]).toBeLessThanOrEqual(-1 + 1e-6);
    for (let k = 0; k < 3; k++) {
      expect(bent.min[k]).toBeGreaterThanOrEqual(model.motionBounds.min[k] - 1e-6);
      expect(bent.max[k]).toBeLessThanOrEqual(model.motionBounds.max[k] + 1e-6);
    }
  });
});

describe('the morph cube: one target lifting the top face by 1, "Grow" weighing it 0 to 1', () => {
  it('reads the target and the default weight; posing moves the weight the part draws with', async () => {
    const model = await load('public/models/morph-cube.glb');
    const [part] = model.parts;
    expect(part.mesh.morphTargets!.length).toBe(1);
    expect(model.nodes.weights[part.node]).toEqual(new Float32Array([0]));
    model.pose('Grow', 0.25);
    sync(model);
    expectNear([...part.deformation!.morphWeights!], [0.25]);
    expect(model.worldBounds().max[1]).toBeCloseTo(1.25, 5);
    model.pose(null);
    sync(model);
    expectNear([...part.deformation!.morphWeights!], [0]);
    // Grown: 1 and the full lift, and the margin for arcs between samples (2% of the diagonal).
    expect(model.motionBounds.max[1]).toBeGreaterThanOrEqual(2);
    expect(model.motionBounds.max[1]).toBeLessThan(2 + 0.03 * Math.hypot(1, 2, 1));
  });
});

describe('the walker: 20 joints, "Walk" and "Idle"', () => {
  it('reads both clips, its two primitives on one skin, and bounds that stand on the floor', async () => {
    const model = await load('public/models/walker.glb');
    expect(model.animations.map((clip) => clip.name)).toEqual(['Walk', 'Idle']);
    expect(model.animations.map((clip) => clip.duration)).toEqual([1, 2]);
    expect(model.animation('Idle')!.channels[0].sampler.interpolation).toBe('CUBICSPLINE');
    expect(model.skins[0].jointCount).toBe(20);
    expect(model.parts.length).toBe(2);
    const vertices = model.parts.reduce((sum, part) => sum + part.mesh.positions.length / 3, 0);
    expect(vertices).toBeGreaterThan(4500);
    expect(vertices).toBeLessThan(6000);
    expect(model.localBounds.min[1]).toBeGreaterThan(-0.1);
    expect(model.localBounds.max[1]).toBeGreaterThan(1.7);
    expect(model.localBounds.max[1]).toBeLessThan(2);
    // Walking, every pose stays inside the motion bounds.
    for (let t = 0; t <= 1; t += 0.05) {
      model.pose('Walk', t);
      const bounds = model.worldBounds();
      for (let k = 0; k < 3; k++) {
        expect(bounds.min[k]).toBeGreaterThanOrEqual(model.motionBounds.min[k] - 1e-5);
        expect(bounds.max[k]).toBeLessThanOrEqual(model.motionBounds.max[k] + 1e-5);
      }
    }
  });
});

describe('bad animations: left out with the animation, the channel and the reason; the rest kept', () => {
  it('keeps "Spin" and names "Backwards", "Short" and "Lost"', async () => {
    const model = await load('tests/fixtures/gltf/bad-animations.gltf');
    expect(model.animations.map((clip) => clip.name)).toEqual(['Spin']);
    expect(model.problems.length).toBe(3);
    const [lost, backwards, short] = model.problems;
    expect(lost).toMatch(/^glTF "bad-animations\.gltf": animation 3 \("Lost"\) is left out \(the model is drawn without it\): channel 0 targets node 7, which does not exist \(there are 1\)$/);
    expect(backwards).toMatch(/animation 1 \("Backwards"\) is left out .*channel 0 \(translation of node 0 "box"\): key time 2 \(0\.5\) is not after key time 1 \(1\): times must increase/);
    expect(short).toMatch(/animation 2 \("Short"\) is left out .*channel 0 \(scale of node 0 "box"\): the sampler's output has 6 numbers where its 3 key times ask for 9 \(3 a key\)/);
  });

  it('poses by name or index, and says which animations there are when asked for one it lacks', async () => {
    const model = await load('tests/fixtures/gltf/bad-animations.gltf');
    model.pose(0, 1);
    const turned = model.worldBounds();
    model.pose('Spin', 1);
    expect(model.worldBounds()).toEqual(turned);
    expect(() => model.pose('Backwards', 0)).toThrow(/the model has no animation "Backwards" \(it has 1: "Spin"\)/);
  });
});
