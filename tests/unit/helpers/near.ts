/** Epsilon comparison for numbers and number arrays, in the spirit of gl-matrix's own tests. */

/** Throws, naming the first differing index, unless `actual` is within `eps` of `expected`. */
export function expectNear(
  actual: number | ArrayLike<number>,
  expected: number | ArrayLike<number>,
  eps = 1e-6,
): void {
  if (typeof actual === 'number' || typeof expected === 'number') {
    if (typeof actual !== 'number' || typeof expected !== 'number') {
      throw new Error(`expected ${format(expected)}, got ${format(actual)}`);
    }
    if (!(Math.abs(actual - expected) <= eps)) {
      throw new Error(`expected ${expected} ± ${eps}, got ${actual}`);
    }
    return;
  }
  if (actual.length !== expected.length) {
    throw new Error(`expected length ${expected.length}, got ${actual.length}: ${format(actual)}`);
  }
  for (let i = 0; i < actual.length; i++) {
    if (!(Math.abs(actual[i]! - expected[i]!) <= eps)) {
      throw new Error(
        `at [${i}]: expected ${expected[i]} ± ${eps}, got ${actual[i]}\n` +
          `  expected ${format(expected)}\n  actual   ${format(actual)}`,
      );
    }
  }
}

function format(value: number | ArrayLike<number>): string {
  return typeof value === 'number' ? String(value) : `[${Array.from(value).join(', ')}]`;
}
