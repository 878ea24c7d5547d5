import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { lengthType } from '../../src/element/single-term-type';
import { groundProjectedDirection, groundProjectionRadius, type GroundProjection } from '../../src/scene/ground-projection';

// skybox-height's projection (the sky shader's groundProjected, in TypeScript): a ground point
// reads the image in the direction from the centre to it, whoever looks at it; a floor mirror's
// mirrored rays, rising through the ground, read the dome, never the ground.

const P: GroundProjection = { height: 1.5, groundY: 0.25, centerX: 0.5, centerZ: -1, radius: 40 };
const CENTRE = vec3.fromValues(0.5, 1.75, -1);

function through(origin: vec3, point: vec3): vec3 {
  return vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), point, origin));
}

describe('groundProjectedDirection', () => {
  it('leaves the direction alone without a height', () => {
    const d = vec3.normalize(vec3.create(), [0.3, -0.8, 0.2]);
    expect([...groundProjectedDirection(vec3.create(), [1, 2, 3], d, { ...P, height: 0 })]).toEqual([...d]);
  });

  it('reads a ground point from the centre, from any eye', () => {
    const ground = vec3.fromValues(2, P.groundY, 0.5);
    const expected = through(CENTRE, ground);
    for (const eye of [vec3.fromValues(0, 3, 4), vec3.fromValues(-3, 0.5, -2), vec3.fromValues(2.5, 8, 0.5)]) {
      const out = groundProjectedDirection(vec3.create(), eye, through(eye, ground), P);
      for (let i = 0; i < 3; i++) expect(out[i]).toBeCloseTo(expected[i], 6);
    }
    // Straight under the centre is the image's nadir.
    const nadir = groundProjectedDirection(vec3.create(), [0.5, 5, -1], [0, -1, 0], P);
    expect(nadir[1]).toBeCloseTo(-1, 6);
  });

  it('reads the dome where the ray goes up: from the centre, the direction itself', () => {
    const d = vec3.normalize(vec3.create(), [0.2, 0.5, -0.7]);
    const out = groundProjectedDirection(vec3.create(), CENTRE, d, P);
    for (let i = 0; i < 3; i++) expect(out[i]).toBeCloseTo(d[i], 6);
    // From elsewhere, the point where it leaves the dome, seen from the centre (above the ground).
    const eye = vec3.fromValues(3, 1, 2);
    const seen = groundProjectedDirection(vec3.create(), eye, d, P);
    expect(Math.hypot(...seen)).toBeCloseTo(1, 6);
    expect(seen[1]).toBeGreaterThan(0);
    expect(vec3.dot(seen, d)).toBeGreaterThan(0.99);
  });

  it("gives a floor mirror's mirrored ray the dome over the mirror, not the ground it rises through", () => {
    const eye = vec3.fromValues(1, 2.5, 3);
    const mirrorPoint = vec3.fromValues(0.8, P.groundY, -0.5);
    // The mirrored eye (below the floor) and its ray through the mirror point.
    const mirrored = vec3.fromValues(eye[0], 2 * P.groundY - eye[1], eye[2]);
    const ray = through(mirrored, mirrorPoint);
    const seen = groundProjectedDirection(vec3.create(), mirrored, ray, P);
    // The same as the reflected ray followed from the mirror point itself.
    const fromMirror = groundProjectedDirection(vec3.create(), mirrorPoint, ray, P);
    for (let i = 0; i < 3; i++) expect(seen[i]).toBeCloseTo(fromMirror[i], 6);
    // Above the centre's horizon at most a crease's depth (height / radius) below it: never the ground disc.
    expect(seen[1]).toBeGreaterThan(-P.height / P.radius);
  });

  it('keeps the direction for an eye outside the dome looking away from it', () => {
    const d = vec3.fromValues(1, 0, 0);
    expect([...groundProjectedDirection(vec3.create(), [100, 2, 0], d, P)]).toEqual([1, 0, 0]);
  });

  it('puts the dome ten framed distances out, and beyond the height', () => {
    expect(groundProjectionRadius(4, 1.5)).toBe(40);
    expect(groundProjectionRadius(0.1, 3)).toBe(6);
  });
});

describe('skybox-height values', () => {
  const type = lengthType(0, 1000);
  it("reads model-viewer's lengths and plain metres", () => {
    expect(type.parse('1.5m', 'skybox-height')).toBe(1.5);
    expect(type.parse('150cm', 'skybox-height')).toBeCloseTo(1.5, 12);
    expect(type.parse('1500mm', 'skybox-height')).toBeCloseTo(1.5, 12);
    expect(type.parse('2', 'skybox-height')).toBe(2);
    expect(type.accept(0, 'skybox-height')).toBe(0);
  });
  it('refuses angles, percentages, auto, two values and lengths out of range, naming the attribute', () => {
    for (const text of ['30deg', '50%', 'auto', '1m 2m', '-1m', '2km', '1001', '']) {
      expect(() => type.parse(text, 'skybox-height'), text).toThrow(/skybox-height/);
    }
    expect(() => type.accept(-0.5, 'skybox-height')).toThrow(/skybox-height/);
    expect(() => type.accept(Number.NaN, 'skybox-height')).toThrow(/skybox-height/);
  });
});
