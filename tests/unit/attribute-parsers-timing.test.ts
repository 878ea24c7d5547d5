import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { medianMs } from './helpers/timing';

// Timing tests of the attribute value types (a *-timing file: Stryker leaves these out, see
// vitest.stryker.config.ts, as its instrumented code is many times slower than the real one).

/** Every row's parser, called bare, but for free text (alt, URLs and colours are read whole, never as numbers). */
const RAW_PARSERS: [string, (value: string) => unknown][] = PLANAR_MIRROR_ATTRIBUTE_SPECS
  .filter((spec) => spec.type.kind !== 'text' && spec.type.kind !== 'boolean')
  .map((spec) => [spec.name, (value: string) => spec.type.parse(value, spec.name)]);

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
