import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { NUMBER_LIST_MAX_LENGTH, parseNumberList } from '../../src/text/number-list';
import { doublingRatio, medianMs } from './helpers/timing';

// Timing tests of parseNumberList (a *-timing file: Stryker leaves these out, see
// vitest.stryker.config.ts, as its instrumented code is many times slower than the real one).

describe('parseNumberList: time', () => {
  it('reads in linear time: 2x the digits of a bad number take at most 2.5x the time', () => {
    // The old pattern (\d+\.?\d*) tried every split of the digits: 2.3 s for 40,000 of them.
    const bad = (n: number) => `${'1'.repeat(n)}x 0 0`;
    const parseMany = (text: string) => {
      for (let k = 0; k < 200; k++) expect(() => parseNumberList(text, 3, 'center')).toThrow(PlanarMirrorError);
    };
    expect(doublingRatio(bad, parseMany, 2000)).toBeLessThan(2.5);
    const spaces = (n: number) => `1${' '.repeat(n)}2 , ${' ,'.repeat(n / 2)}`;
    const spacedMany = (text: string) => {
      for (let k = 0; k < 200; k++) expect(() => parseNumberList(text, 2, 'size')).toThrow(PlanarMirrorError);
    };
    expect(doublingRatio(spaces, spacedMany, 2000)).toBeLessThan(2.5);
  }, 60_000);

  it(`refuses text over ${NUMBER_LIST_MAX_LENGTH} characters up front, in under 5 ms`, () => {
    const text = `${'1'.repeat(40_000)}x 0 0`;
    expect(medianMs(() => expect(() => parseNumberList(text, 3, 'up')).toThrow(PlanarMirrorError))).toBeLessThan(5);
  });
});
