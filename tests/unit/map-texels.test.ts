import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { texelsPerUnit } from '../../src/math/map-texels';

// The shadow pass's texels to a world unit, by which a glTF part casts its level of detail.

function sunMatrix(halfWidth: number, halfHeight: number, eye: [number, number, number]): mat4 {
  const projection = mat4.ortho(mat4.create(), -halfWidth, halfWidth, -halfHeight, halfHeight, 0.5, 40);
  const view = mat4.lookAt(mat4.create(), eye, [0, 0, 0], Math.abs(eye[1]) > 0.99 * Math.hypot(...eye) ? [0, 0, 1] : [0, 1, 0]);
  return mat4.multiply(mat4.create(), projection, view);
}

describe('texelsPerUnit', () => {
  it('is the map\'s size over the frustum\'s width, wherever the light looks from', () => {
    expect(texelsPerUnit(sunMatrix(5, 5, [0, 10, 0]), 1024)).toBeCloseTo(102.4, 3);
    expect(texelsPerUnit(sunMatrix(5, 5, [6, 7, -3]), 1024)).toBeCloseTo(102.4, 3);
    expect(texelsPerUnit(sunMatrix(5, 5, [6, 7, -3]), 256)).toBeCloseTo(25.6, 3);
  });

  it('takes the finer axis of a frustum narrower one way', () => {
    // 10 units across, 4 high: 1024 texels over 4 units is the finer.
    expect(texelsPerUnit(sunMatrix(5, 2, [3, 8, 2]), 1024)).toBeCloseTo(256, 3);
  });

  it('is 0 for a matrix that is not finite', () => {
    const m = sunMatrix(5, 5, [0, 10, 0]);
    m[0] = Number.NaN;
    expect(texelsPerUnit(m, 1024)).toBe(0);
  });
});
