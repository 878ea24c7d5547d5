import { readFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import { EXTMeshGPUInstancing } from '@gltf-transform/extensions';
import { describe, expect, it } from 'vitest';
import { loadGLTF } from '../../src/loaders/gltf/load-gltf';
import { MeshInstances } from '../../src/scene/mesh-instances';

// EXT_mesh_gpu_instancing through loadGLTF, in Node: the copies a node's accessors give, the
// model's bounds over them, the triangles they count against the limits, and refusals.

const root = new URL('../../', import.meta.url);
const fileOf = (bytes: Uint8Array, name: string): File => new File([bytes as BlobPart], name);

/** A one-triangle mesh under one node with `translations` (and `scales`, when given) as copies. */
async function instancedFile(translations: number[], scales?: number[]): Promise<File> {
  const doc = new Document();
  const instancing = doc.createExtension(EXTMeshGPUInstancing).setRequired(true);
  const buffer = doc.createBuffer();
  const position = doc.createAccessor().setType('VEC3').setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])).setBuffer(buffer);
  const mesh = doc.createMesh().addPrimitive(doc.createPrimitive().setAttribute('POSITION', position));
  const copies = instancing.createInstancedMesh().setAttribute('TRANSLATION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(translations)).setBuffer(buffer));
  if (scales) copies.setAttribute('SCALE', doc.createAccessor().setType('VEC3').setArray(new Float32Array(scales)).setBuffer(buffer));
  doc.createScene().addChild(doc.createNode().setMesh(mesh).setExtension('EXT_mesh_gpu_instancing', copies));
  return fileOf(await new NodeIO().registerExtensions([EXTMeshGPUInstancing]).writeBinary(doc), 'instanced.glb');
}

describe('EXT_mesh_gpu_instancing', () => {
  it('reads the instanced grid: six nodes of 24 copies, the bounds of all 144 boxes', async () => {
    const model = await loadGLTF(fileOf(new Uint8Array(readFileSync(new URL('public/models/box-grid-instanced.glb', root))), 'box-grid-instanced.glb'));
    expect(model.parts).toHaveLength(6);
    expect(model.parts.map((part) => part.instances?.count)).toEqual([24, 24, 24, 24, 24, 24]);
    // Copy 0 of node 1 is the grid's second box: x = 2 * 1 - 11.
    expect(Array.from(model.parts[1].instances!.matrices.subarray(12, 15))).toEqual([-9, 0.5, -11]);
    expect(model.localBounds.min).toEqual([-11.5, 0, -11.5]);
    expect(model.localBounds.max).toEqual([11.5, 1, 11.5]);
  });

  it('places copies by translation and scale', async () => {
    const model = await loadGLTF(await instancedFile([0, 0, 0, 10, 0, 0], [1, 1, 1, 3, 3, 3]));
    const m = model.parts[0].instances!.matrices;
    expect(Array.from(m.subarray(16, 32))).toEqual([3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3, 0, 10, 0, 0, 1]);
    expect(model.localBounds.max).toEqual([13, 3, 0]);
  });

  it('counts every copy against maxTriangles', async () => {
    const file = await instancedFile(Array.from({ length: 30 }, (_, i) => [i, 0, 0]).flat());
    await expect(loadGLTF(file, { maxTriangles: 20 })).rejects.toThrow(/30 copies .*triangle limit/);
    await expect(loadGLTF(await instancedFile(Array.from({ length: 30 }, (_, i) => [i, 0, 0]).flat()), { maxTriangles: 30 })).resolves.toBeDefined();
  });

  it('refuses copies whose attributes disagree in count', async () => {
    await expect(loadGLTF(await instancedFile([0, 0, 0, 1, 0, 0], [1, 1, 1]))).rejects.toThrow(/disagree in count \(2, 1\)/);
  });
});

describe('MeshInstances', () => {
  it('refuses matrices that are not 16 finite numbers a copy', () => {
    expect(() => new MeshInstances(new Float32Array(15))).toThrow(/16 numbers a copy/);
    const bad = new Float32Array(32);
    bad[20] = Number.NaN;
    expect(() => new MeshInstances(bad)).toThrow(/instance 1's matrix/);
  });

  it('bounds every copy of a mesh sphere', () => {
    const matrices = new Float32Array(32);
    matrices.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -4, 0, 0, 1], 0);
    matrices.set([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 4, 0, 0, 1], 16);
    const instances = new MeshInstances(matrices);
    instances.updateBounds(new Float32Array([0, 0, 0, 1]) as never);
    // From x = -5 (copy 0, radius 1) to x = 6 (copy 1, radius 2): centre 0.5.
    expect(instances.bounds[0]).toBeCloseTo(0.5, 6);
    expect(instances.bounds[3]).toBeGreaterThanOrEqual(5.5);
  });
});
