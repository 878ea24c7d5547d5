import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { MeshData } from '../geometry/mesh-data.js';
import type { MeshDeformation } from '../scene/mesh-deformation.js';
import type { MeshInstances } from '../scene/mesh-instances.js';
import type { MeshMaterial } from '../scene/material.js';
import type { SceneObject } from '../scene/scene-object.js';

/**
 * The transmissive draws of one recursion level (KHR_materials_transmission), held back from
 * the level's opaque draws until its copy of the drawing buffer is made, then drawn in the
 * order they came. Each keeps its object, mesh, material, pose, copies, on-screen radius and a copy of
 * its model matrix (an object may reuse one matrix for several draws). The storage grows to
 * the most a level had and is then reused: nothing is allocated per frame.
 */
export class DeferredDraws {
  private readonly objects: SceneObject[] = [];
  private readonly meshes: MeshData[] = [];
  private readonly materials: MeshMaterial[] = [];
  private readonly deformations: (MeshDeformation | undefined)[] = [];
  private readonly instanceSets: (MeshInstances | undefined)[] = [];
  private readonly models: mat4[] = [];
  private radii = new Float64Array(8);

  get length(): number {
    return this.objects.length;
  }

  add(object: SceneObject, mesh: MeshData, model: ReadonlyMat4, material: MeshMaterial, deformation: MeshDeformation | undefined, instances: MeshInstances | undefined, pixelRadius: number): void {
    const n = this.objects.length;
    if (n >= this.radii.length) {
      const radii = new Float64Array(this.radii.length * 2);
      radii.set(this.radii);
      this.radii = radii;
    }
    if (n >= this.models.length) this.models.push(mat4.create());
    this.objects.push(object);
    this.meshes.push(mesh);
    this.materials.push(material);
    this.deformations.push(deformation);
    this.instanceSets.push(instances);
    mat4.copy(this.models[n], model);
    this.radii[n] = pixelRadius;
  }

  object(i: number): SceneObject {
    return this.objects[i];
  }

  mesh(i: number): MeshData {
    return this.meshes[i];
  }

  model(i: number): ReadonlyMat4 {
    return this.models[i];
  }

  material(i: number): MeshMaterial {
    return this.materials[i];
  }

  deformation(i: number): MeshDeformation | undefined {
    return this.deformations[i];
  }

  instances(i: number): MeshInstances | undefined {
    return this.instanceSets[i];
  }

  pixelRadius(i: number): number {
    return this.radii[i];
  }

  /** Empties the list (the storage and matrices stay; the objects are let go of). */
  clear(): void {
    this.objects.length = 0;
    this.meshes.length = 0;
    this.materials.length = 0;
    this.deformations.length = 0;
    this.instanceSets.length = 0;
  }
}
