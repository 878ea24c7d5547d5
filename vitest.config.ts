import { defineConfig } from 'vitest/config';

// Unit tests run in Node: the math is pure and needs no browser. fast-check is seeded
// (tests/unit/setup/fast-check-seed.ts) so that `npm test` is deterministic.
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/unit/setup/fast-check-seed.ts'],
  },
});
