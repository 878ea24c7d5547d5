import { PlanarMirrorError } from '../errors.js';

/**
 * Counts the GPU objects a context has created and deleted, so tests can prove that
 * connect/disconnect cycles and context restores leak nothing.
 */
export class GLResources {
  created = 0;
  deleted = 0;
  /** Bytes of scene data on the GPU now: mesh buffers and textures, with their mipmaps. */
  dataBytes = 0;

  /** Objects alive now. */
  get live(): number {
    return this.created - this.deleted;
  }

  track<T>(object: T | null, what: string): T {
    if (object === null) throw new PlanarMirrorError(`could not create ${what} (is the context lost?)`);
    this.created++;
    return object;
  }

  release(): void {
    this.deleted++;
  }
}
