import type { GLDevice } from './gl-device.js';
import type { GpuCache, GpuResource } from './gpu-cache.js';

/**
 * One user's hold on a keyed target in the device's GPU cache, which is the pool: one shadow
 * map per size, one view target per sample count, one gloss target per view size, each shared
 * by every renderer that holds its key and freed with the last. A hold has one key at a time;
 * {@link take} with another one acquires the new target before it lets go of the old, so a
 * target that another user still holds is never freed, and one that the new key shares never
 * made again, in between.
 */
export class TargetHold<K extends object, T extends GpuResource> {
  private key: K | null = null;
  private held: T | null = null;

  constructor(
    private readonly cache: GpuCache,
    private readonly create: (device: GLDevice, key: K) => T,
  ) {}

  /** The target held now: null before the first {@link take}, after `take(null)` and after {@link release}. */
  get target(): T | null {
    return this.held;
  }

  /**
   * The target of `key` (null: none), acquired when `key` is not the one held, the old one
   * released. Keys are compared by identity (each kind's key function returns one object per
   * value), so the frame loop's call with an unchanged key does nothing more.
   */
  take(key: K): T;
  take(key: K | null): T | null;
  take(key: K | null): T | null {
    if (key === this.key) return this.held;
    const old = this.key;
    this.held = key ? this.cache.acquire(key, this.create) : null;
    this.key = key;
    if (old) this.cache.release(old);
    return this.held;
  }

  /** Lets go of the target (freed when no one else holds it); safe to call twice. */
  release(): void {
    this.take(null);
  }
}
