import type { MeshData } from '../geometry/mesh-data.js';
import type { GLDevice } from './gl-device.js';
import { GpuMesh } from './gpu-mesh.js';

/**
 * One GPU copy of each geometry per context, counted by its users: every element's teapot
 * (one shared MeshData) draws from the same buffers, which go when the last user releases them.
 */
export class MeshCache {
  private readonly entries = new Map<MeshData, { mesh: GpuMesh; users: number }>();

  constructor(private readonly device: GLDevice) {}

  /** The mesh of `data` on this context, uploaded on first use; pair with {@link release}. */
  acquire(data: MeshData): GpuMesh {
    let entry = this.entries.get(data);
    if (entry === undefined) {
      entry = { mesh: new GpuMesh(this.device, data), users: 0 };
      this.entries.set(data, entry);
    }
    entry.users++;
    return entry.mesh;
  }

  release(data: MeshData): void {
    const entry = this.entries.get(data);
    if (entry === undefined) return;
    if (--entry.users > 0) return;
    entry.mesh.dispose();
    this.entries.delete(data);
  }

  /** Meshes alive on this context. */
  get size(): number {
    return this.entries.size;
  }
}
