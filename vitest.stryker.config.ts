import { defineConfig, mergeConfig } from 'vitest/config';
import base from './vitest.config';

// The unit suite as Stryker runs it (stryker.config.mjs): the whole of vitest.config.ts less
// - the OBJ suites. They test the OBJ parser and loader, which are not mutated; they reach a
//   mutated file only through the decimal scanner (src/text/decimal-syntax.ts), which its own
//   tests cover directly (tests/unit/decimal-syntax.test.ts). With per-test coverage every
//   decimal-syntax mutant re-ran them, and their timing and 32 MB cases take about 7 s a run:
//   most of the hour `npm run mutate` took.
// - the timing tests (*-timing.test.ts): Stryker's instrumented code runs many times slower than
//   the real code, so a time limit fails there (the initial run stopped on one at 60 s), and a
//   mutant "killed" by a timing would be killed by chance.
// `npm test` still runs all of them.
export default mergeConfig(
  base,
  defineConfig({
    test: {
      exclude: ['tests/unit/geometry-obj.test.ts', 'tests/unit/load-obj.test.ts', 'tests/unit/*-timing.test.ts'],
    },
  }),
);
