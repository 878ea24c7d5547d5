import { describe, expect, it } from 'vitest';
import * as math from '../../src/math';
import { farCornerDot, obliqueChoice, obliqueProjectionNO } from '../../src/math/oblique';
import { mirrorBasis, mirrorQuadCorners } from '../../src/math/mirror-quad';
import * as plane from '../../src/math/plane';
import { reflectionMatrix } from '../../src/math/reflection';
import * as text from '../../src/text';
import { parseNumberList } from '../../src/text/number-list';
import { parsePlane } from '../../src/text/plane-text';
import { parseSize } from '../../src/text/size-text';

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

describe('src/text/index', () => {
  it('re-exports the parse functions core exported from math before', () => {
    expect({ ...text }).toEqual({ parseNumberList, parsePlane, parseSize });
  });
});
