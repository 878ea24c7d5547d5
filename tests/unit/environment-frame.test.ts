import { mat3, mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { environmentFromRendered } from '../../src/math/environment-frame';
import { reflectionMatrix } from '../../src/math/reflection';
import { expectNear } from './helpers/near';

const look = (frame: mat3, direction: readonly number[]) => vec3.transformMat3(vec3.create(), direction as vec3, frame);

describe('environmentFromRendered', () => {
  it('identity reflection, no turn: the identity', () => {
    const out = mat3.create();
    expect(environmentFromRendered(out, mat4.create(), 0)).toBe(out);
    expectNear(out, Array.from(mat3.create()));
  });

  it('turned 90°: what the image shows towards +X is seen towards −Z (counter-clockwise from above)', () => {
    const frame = environmentFromRendered(mat3.create(), mat4.create(), 90);
    // Looking towards −Z reads the environment where +X was.
    expectNear(look(frame, [0, 0, -1]), [1, 0, 0]);
    expectNear(look(frame, [1, 0, 0]), [0, 0, 1]);
    expectNear(look(frame, [0, 1, 0]), [0, 1, 0]);
  });

  it('a floor reflection: a ray going down in the reflected pass reads the sky above', () => {
    const floor = reflectionMatrix(mat4.create(), [0, 1, 0, 0]);
    expectNear(look(environmentFromRendered(mat3.create(), floor, 0), [0.6, -0.8, 0]), [0.6, 0.8, 0]);
    // And the turn applies after the reflection: the environment turns, not the mirror.
    expectNear(look(environmentFromRendered(mat3.create(), floor, 90), [0, -1, 0]), [0, 1, 0]);
    expectNear(look(environmentFromRendered(mat3.create(), floor, 90), [0, 0, -1]), [1, 0, 0]);
  });

  it('inputs untouched; 360° is no turn; the result is orthogonal', () => {
    const wall = reflectionMatrix(mat4.create(), [0.6, 0, 0.8, -3]);
    const copy = Array.from(wall);
    const a = environmentFromRendered(mat3.create(), wall, 37);
    expect(Array.from(wall)).toEqual(copy);
    expectNear(environmentFromRendered(mat3.create(), wall, 360), Array.from(environmentFromRendered(mat3.create(), wall, 0)), 1e-6);
    const product = mat3.multiply(mat3.create(), a, mat3.transpose(mat3.create(), a));
    expectNear(product, Array.from(mat3.create()), 1e-6);
  });
});
