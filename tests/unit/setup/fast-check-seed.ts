import fc from 'fast-check';

// The property tests run with one fixed seed in `npm test`, so CI is reproducible: a red run is
// a real regression, never the luck of the draw. Exploring new cases is `npm run fuzz`, which
// sets FAST_CHECK_SEED to a fresh random seed each round and prints it; any failure it finds
// is then reproduced with `FAST_CHECK_SEED=<seed> npx vitest run` and pinned as a plain test.
const DEFAULT_SEED = 20261215;

const requested = process.env.FAST_CHECK_SEED;
const seed = requested === undefined || requested === '' ? DEFAULT_SEED : Number(requested);
if (!Number.isSafeInteger(seed)) {
  throw new Error(`FAST_CHECK_SEED must be an integer, got ${JSON.stringify(requested)}`);
}
fc.configureGlobal({ seed });
