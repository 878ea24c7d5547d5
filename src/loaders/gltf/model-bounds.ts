import { mat4, vec3, type ReadonlyMat4 } from 'gl-matrix';
import type { Bounds } from '../../geometry/mesh-data.js';
import type { ModelPart } from './model-part.js';

const corner = vec3.create();
const combined = mat4.create();

/**
 * The axis-aligned bounds of every vertex of `parts`, each under its node matrix and then
 * `model` (omit it for the model's own space). Exact (each vertex is transformed, not a box's
 * corners); no parts give min = max = (0, 0, 0).
 */
export function boundsOfParts(parts: readonly ModelPart[], model?: ReadonlyMat4): Bounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const part of parts) {
    const m = model ? mat4.multiply(combined, model, part.matrix) : part.matrix;
    const p = part.mesh.positions;
    for (let i = 0; i < p.length; i += 3) {
      vec3.set(corner, p[i], p[i + 1], p[i + 2]);
      vec3.transformMat4(corner, corner, m);
      for (let k = 0; k < 3; k++) {
        if (corner[k] < min[k]) min[k] = corner[k];
        if (corner[k] > max[k]) max[k] = corner[k];
      }
    }
  }
  if (min[0] > max[0]) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min, max };
}

/** Where a camera looks and how far back it stands to see a box whole. */
export interface Framing {
  /** The box's centre. */
  readonly target: [number, number, number];
  /** From the target, along any direction. */
  readonly distance: number;
}

/** The smallest radius framed: a box of one point still gets a camera outside it. */
export const MIN_FRAMED_RADIUS = 1e-3;

/**
 * The camera distance at which the box's bounding sphere (centre, half diagonal r) just fits a
 * vertical field of view `fovY` (radians): the sphere touches the view cone's sides when
 * `distance · sin(fovY / 2) = r`, whatever the direction the camera looks from. A wider canvas
 * shows more at the sides; a narrower one should widen fovY to its horizontal field first.
 */
export function frameBounds(bounds: Bounds, fovY: number): Framing {
  const { min, max } = bounds;
  const target: [number, number, number] = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  const radius = Math.max(Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2, MIN_FRAMED_RADIUS);
  return { target, distance: radius / Math.sin(fovY / 2) };
}
