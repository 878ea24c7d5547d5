import type { GLDevice } from './gl-device.js';

/** Anything that holds GPU objects and can free them. */
export interface GpuResource {
  dispose(): void;
}

/** A class whose one instance per device the cache makes on first use (a program, say). */
export type SharedResourceType<T extends GpuResource> = new (device: GLDevice) => T;

interface CountedEntry {
  readonly resource: GpuResource;
  users: number;
}

/**
 * The one owner of every GPU object on a device. Two kinds of entry:
 * - shared: one instance per class, made on first use and kept for the device's life (the
 *   programs, which every renderer on the context uses and which are small);
 * - counted: one per data object (a MeshData, a shadow-map key, a scene object drawn with
 *   resources of its own), made by the first {@link acquire} and freed by the last
 *   {@link release}. Renderers record what they acquired (render/gpu-uses.ts), so what a scene
 *   drops is freed, and what two elements share is kept until neither uses it.
 */
export class GpuCache {
  private readonly sharedEntries = new Map<SharedResourceType<GpuResource>, GpuResource>();
  private readonly countedEntries = new Map<object, CountedEntry>();

  constructor(private readonly device: GLDevice) {}

  /** The device's instance of `type`, made with `new type(device)` on first use. */
  shared<T extends GpuResource>(type: SharedResourceType<T>): T {
    let resource = this.sharedEntries.get(type);
    if (resource === undefined) {
      resource = new type(this.device);
      this.sharedEntries.set(type, resource);
    }
    return resource as T;
  }

  /**
   * The resource of `key`, made by `create` when nobody holds it; each call is one more user
   * that must {@link release} it.
   */
  acquire<K extends object, T extends GpuResource>(key: K, create: (device: GLDevice, key: K) => T): T {
    let entry = this.countedEntries.get(key);
    if (entry === undefined) {
      entry = { resource: create(this.device, key), users: 0 };
      this.countedEntries.set(key, entry);
    }
    entry.users++;
    return entry.resource as T;
  }

  /** Whether `key` has a resource now (someone holds it). */
  has(key: object): boolean {
    return this.countedEntries.has(key);
  }

  /** One user fewer of `key`'s resource; the last one frees it. Unknown keys are ignored. */
  release(key: object): void {
    const entry = this.countedEntries.get(key);
    if (entry === undefined) return;
    if (--entry.users > 0) return;
    this.countedEntries.delete(key);
    entry.resource.dispose();
  }

  /** How many counted resources are instances of `type` (diagnostics: meshes, shadow maps). */
  countOf(type: abstract new (...args: never[]) => unknown): number {
    let count = 0;
    for (const entry of this.countedEntries.values()) if (entry.resource instanceof type) count++;
    return count;
  }

  /** How many shared resources (programs) live on the device. */
  get sharedCount(): number {
    return this.sharedEntries.size;
  }

  /** Frees everything, whoever holds it (the device is done with). Safe to call twice. */
  dispose(): void {
    const counted = [...this.countedEntries.values()];
    const shared = [...this.sharedEntries.values()];
    this.countedEntries.clear();
    this.sharedEntries.clear();
    for (const entry of counted) entry.resource.dispose();
    for (const resource of shared) resource.dispose();
  }
}
