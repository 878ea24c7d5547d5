/** fast-check generators shared by the math properties. */
import fc from 'fast-check';

/** How many random cases each property runs. */
export const RUNS = 2000;

const unit = fc.double({ min: -1, max: 1, noNaN: true });

/** A unit vector from a random vec3 of length at least 0.1 (so normalising is well-conditioned). */
export const unitVector: fc.Arbitrary<[number, number, number]> = fc
  .tuple(unit, unit, unit)
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => {
    const l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l];
  });

/** A normalised plane (a, b, c, d) with d in [-50, 50]. */
export const plane: fc.Arbitrary<[number, number, number, number]> = fc
  .tuple(unitVector, fc.double({ min: -50, max: 50, noNaN: true }))
  .map(([n, d]) => [n[0], n[1], n[2], d]);

/** A point with coordinates in [-100, 100]. */
export const point: fc.Arbitrary<[number, number, number]> = fc.tuple(
  fc.double({ min: -100, max: 100, noNaN: true }),
  fc.double({ min: -100, max: 100, noNaN: true }),
  fc.double({ min: -100, max: 100, noNaN: true }),
);
