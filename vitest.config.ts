import { defineConfig } from 'vitest/config';

// Unit tests run in Node: the math is pure and needs no browser.
export default defineConfig({
  test: { include: ['tests/unit/**/*.test.ts'], environment: 'node' },
});
