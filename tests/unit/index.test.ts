import { describe, expect, it } from 'vitest';
import * as math from '../../src/math';
import { farCornerDot, obliqueChoice, obliqueProjectionNO } from '../../src/math/oblique';
import { mirrorBasis, mirrorQuadCorners } from '../../src/math/mirror-quad';
import * as plane from '../../src/math/plane';
import { reflectionMatrix } from '../../src/math/reflection';

describe('src/math/index', () => {
  it('re-exports every module', () => {
    const { normalizeComponents: _internal, ...publicPlane } = plane;
    expect(math).toMatchObject({
      ...publicPlane,
      obliqueChoice,
      farCornerDot,
      obliqueProjectionNO,
      mirrorBasis,
      mirrorQuadCorners,
      reflectionMatrix,
    });
  });

  it('keeps numbers only: no text parser', () => {
    expect(Object.keys(math).filter((name) => name.startsWith('parse'))).toEqual([]);
  });
});
