import { checkMeshData, type MeshData } from '../geometry/mesh-data.js';
import type { GLDevice } from '../gl/gl-device.js';
import type { GpuResource } from '../gl/gpu-cache.js';
import { GpuDeformation } from '../gl/gpu-deformation.js';
import { GpuInstances } from '../gl/gpu-instances.js';
import { GpuMesh } from '../gl/gpu-mesh.js';
import type { MeshInstances } from '../scene/mesh-instances.js';
import type { MeshDeformation } from '../scene/mesh-deformation.js';
import { GpuTexture } from '../gl/gpu-texture.js';
import type { Texture } from '../scene/texture.js';
import type { SceneObject } from '../scene/scene-object.js';
import type { Mirror } from './mirror.js';

function createGpuMesh(device: GLDevice, data: MeshData): GpuMesh {
  checkMeshData(data, 'drawMesh');
  return new GpuMesh(device, data);
}

/** A scene object's hold on the device: the last one lets the object free what it made. */
function createObjectHold(device: GLDevice, object: SceneObject): GpuResource {
  return { dispose: () => object.releaseGPU?.(device.gl) };
}

function createGpuDeformation(device: GLDevice, deformation: MeshDeformation): GpuDeformation {
  return new GpuDeformation(device, deformation);
}

function createGpuInstances(device: GLDevice, instances: MeshInstances): GpuInstances {
  return new GpuInstances(device, instances);
}

function createGpuTexture(device: GLDevice, texture: Texture): GpuTexture {
  return new GpuTexture(device, texture);
}

/** What one scene object drew with: its meshes, textures and deformations, by their data. */
type ObjectResources = Map<object, GpuResource>;

/**
 * What one renderer holds in its device's GPU cache, and for whom: each scene object it drew
 * (and the meshes that object drew), and each mirror's quad. The renderer lets go of an object's
 * share when the object leaves the scene, of a quad when its mirror leaves or changes shape,
 * and of everything when it is disposed; the cache frees a resource when its last holder, in any
 * renderer on the context, lets go.
 */
export class GpuUses {
  private readonly objects = new Map<SceneObject, ObjectResources>();
  private readonly quads = new Map<Mirror, { data: MeshData; mesh: GpuMesh }>();

  /** Counts {@link releaseObject}s that let go of something: what was held before one may not be now. */
  releases = 0;

  constructor(private readonly device: GLDevice) {}

  /** Records that `object` is drawn by this renderer (once; the first time it holds the object). */
  hold(object: SceneObject): void {
    if (this.objects.has(object)) return;
    this.objects.set(object, new Map());
    this.device.cache.acquire(object, createObjectHold);
  }

  /** The GPU copy of `data`, drawn by `object` (which {@link hold} recorded). */
  mesh(object: SceneObject, data: MeshData): GpuMesh {
    // Objects with the same geometry (every element's teapot) share one copy on the GPU.
    return this.resource(object, data, createGpuMesh);
  }

  /** The GPU copy of a posed instance's joint matrices and morph weights, drawn by `object`. */
  deformation(object: SceneObject, deformation: MeshDeformation): GpuDeformation {
    return this.resource(object, deformation, createGpuDeformation);
  }

  /** The GPU copy of a set of instance matrices, drawn by `object`. */
  instances(object: SceneObject, instances: MeshInstances): GpuInstances {
    return this.resource(object, instances, createGpuInstances);
  }

  /** The GPU copy of `texture`, drawn by `object`; null when it is not on the GPU yet and the frame's upload budget is spent. */
  texture(object: SceneObject, texture: Texture): GpuTexture | null {
    const warm = this.device.warm;
    if (!this.device.cache.has(texture) && !warm.takeUpload()) return null;
    const gpu = this.resource(object, texture, createGpuTexture);
    // A large image still going up a strip a frame (gl/texture-strips.ts) is left out meanwhile.
    if (gpu.ready()) return gpu;
    warm.defer();
    return null;
  }

  private resource<K extends object, T extends GpuResource>(object: SceneObject, key: K, create: (device: GLDevice, key: K) => T): T {
    let held = this.objects.get(object);
    if (held === undefined) {
      this.hold(object);
      held = this.objects.get(object) as ObjectResources;
    }
    let resource = held.get(key) as T | undefined;
    if (resource === undefined) {
      resource = this.device.cache.acquire(key, create);
      held.set(key, resource);
    }
    return resource;
  }

  /** Lets go of everything `object` held (it left the scene). */
  releaseObject(object: SceneObject): void {
    const meshes = this.objects.get(object);
    if (meshes === undefined) return;
    this.releases++;
    this.objects.delete(object);
    const cache = this.device.cache;
    for (const data of meshes.keys()) cache.release(data);
    cache.release(object);
  }

  /** The surface of `mirror` (its quad, or any outline) on the GPU, uploaded again after a change of its shape. */
  quad(mirror: Mirror): GpuMesh {
    const data = mirror.surfaceData;
    const held = this.quads.get(mirror);
    if (held !== undefined && held.data === data) return held.mesh;
    if (held !== undefined) this.device.cache.release(held.data);
    const mesh = this.device.cache.acquire(data, createGpuMesh);
    this.quads.set(mirror, { data, mesh });
    return mesh;
  }

  /** Lets go of the quads of mirrors not in `mirrors` (they were removed). */
  keepQuadsOf(mirrors: readonly Mirror[]): void {
    for (const [mirror, held] of this.quads) {
      if (mirrors.includes(mirror)) continue;
      this.quads.delete(mirror);
      this.device.cache.release(held.data);
    }
  }

  /** Lets go of everything (the renderer is disposed); safe to call twice. */
  releaseAll(): void {
    for (const object of [...this.objects.keys()]) this.releaseObject(object);
    this.keepQuadsOf([]);
  }
}
