import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import {
  parseCameraOrbit,
  parseChoice,
  parseDirection,
  parseInteger,
  parseNumberInRange,
  parseShadowMapSize,
  parseSwitch,
  parseVector3,
} from '../../src/text/attribute-parsers';
import { parsePlane } from '../../src/text/plane-text';
import { parseSize } from '../../src/text/size-text';
import { medianMs } from './helpers/timing';

// Timing tests of the attribute parsers (a *-timing file: Stryker leaves these out, see
// vitest.stryker.config.ts, as its instrumented code is many times slower than the real one).

/** Every parser, called bare. */
const RAW_PARSERS: [string, (value: string) => unknown][] = [
  ['alpha', (v) => parseNumberInRange(v, 'alpha', 0, 1)],
  ['clipping', (v) => parseChoice(v, 'clipping', ['oblique', 'discard', 'none'])],
  ['paused', (v) => parseSwitch(v, 'paused')],
  ['recursion', (v) => parseInteger(v, 'recursion', 1, Number.MAX_SAFE_INTEGER)],
  ['shadow-map-size', (v) => parseShadowMapSize(v, 'shadow-map-size')],
  ['camera-target', (v) => parseVector3(v, 'camera-target')],
  ['up', (v) => parseDirection(v, 'up')],
  ['camera-orbit', (v) => parseCameraOrbit(v, 'camera-orbit')],
  ['plane', (v) => parsePlane(v)],
  ['size', (v) => parseSize(v)],
];

describe('attribute parsers: huge values', () => {
  // A long bad number took the old number pattern 2.3 s per value of 40,000 characters, and the
  // message repeated the value three times (a 1 MB value made a 3 MB warning).
  const HUGE: [string, string][] = [
    ['a long bad number', `${'1'.repeat(40_000)}x 0 0 0`],
    ['1 MB of markup', `<img src=x onerror=alert(1)>${'9'.repeat(1_000_000)}`],
    ['1 MB of spaces', ` 1${' '.repeat(1_000_000)}1 `],
  ];
  for (const [what, value] of HUGE) {
    it(`${what}: every parser refuses it within 20 ms, quoting at most 200 characters`, () => {
      for (const [attribute, parse] of RAW_PARSERS) {
        let message = '';
        const ms = medianMs(() => {
          try {
            parse(value);
          } catch (error) {
            expect(error).toBeInstanceOf(PlanarMirrorError);
            message = (error as Error).message;
          }
        }, 3);
        expect(ms, attribute).toBeLessThan(20);
        expect(message.length, `${attribute}: ${message.slice(0, 300)}`).toBeLessThan(500);
        expect(message, attribute).toContain(`(${value.length} characters)`);
      }
    }, 60_000);
  }
});
