import { describe, expect, it } from 'vitest';
import * as math from '../../src/math';
import { parseNumberList } from '../../src/math/number-list';
import { farCornerDot, obliqueChoice, obliqueProjectionNO } from '../../src/math/oblique';
import { mirrorBasis, mirrorQuadCorners } from '../../src/math/mirror-quad';
import * as plane from '../../src/math/plane';
import { reflectionMatrix } from '../../src/math/reflection';
import { parseSize } from '../../src/math/size';

describe('src/math/index', () => {
  it('re-exports every module', () => {
    expect(math).toMatchObject({
      ...plane,
      parseNumberList,
      obliqueChoice,
      farCornerDot,
      obliqueProjectionNO,
      mirrorBasis,
      mirrorQuadCorners,
      reflectionMatrix,
      parseSize,
    });
  });
});
