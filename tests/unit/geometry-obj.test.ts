import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { computeBounds } from '../../src/geometry/mesh-data';
import { OBJ_DEFAULT_MAX_TRIANGLES, parseOBJ } from '../../src/loaders/obj/obj';
import { OBJParser } from '../../src/loaders/obj/obj-parser';
import { expectWellFormed, windingAgreement } from './geometry-checks';
import { gridOBJ } from './helpers/obj-text';
import { doublingRatio, medianMs } from './helpers/timing';

const TRIANGLE = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';

function parseError(text: string, options?: Parameters<typeof parseOBJ>[1]): PlanarMirrorError {
  try {
    parseOBJ(text, options);
  } catch (error) {
    expect(error).toBeInstanceOf(PlanarMirrorError);
    return error as PlanarMirrorError;
  }
  throw new Error('parseOBJ did not throw');
}

describe('parseOBJ: what it reads', () => {
  it('reads v and f, computing smooth normals when none are given', () => {
    const mesh = parseOBJ(`${TRIANGLE}f 1 2 3\n`);
    expectWellFormed(mesh);
    expect(Array.from(mesh.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2]);
    expect(Array.from(mesh.normals)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  it('reads each corner form: v, v/vt, v//vn, v/vt/vn', () => {
    const withNormals = `${TRIANGLE}vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\nvn 0 1 0\n`;
    expect(Array.from(parseOBJ(`${TRIANGLE}vt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n`).indices)).toEqual([0, 1, 2]);
    const a = parseOBJ(`${withNormals}f 1//1 2//1 3//2\n`);
    const b = parseOBJ(`${withNormals}f 1/1/1 2/2/1 3/3/2\n`);
    for (const mesh of [a, b]) {
      expectWellFormed(mesh);
      // Given normals are used, normalised.
      expect(Array.from(mesh.normals)).toEqual([0, 0, 1, 0, 0, 1, 0, 1, 0]);
    }
  });

  it('makes one vertex per distinct (v, vn) pair', () => {
    const text = `${TRIANGLE}v 1 1 0\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//1\nf 2//2 4//2 3//2\n`;
    const mesh = parseOBJ(text);
    expect(mesh.positions.length / 3).toBe(6);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 3, 4, 5]);
  });

  it('ignores vn when some corners have none, and shares vertices by position', () => {
    const mesh = parseOBJ(`${TRIANGLE}v 1 1 0\nvn 1 0 0\nf 1//1 2//1 3//1\nf 2 4 3\n`);
    expect(mesh.positions.length / 3).toBe(4);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 1, 3, 2]);
    expect(Array.from(mesh.normals.subarray(0, 3))).toEqual([0, 0, 1]);
  });

  it('replaces a zero normal by the computed one', () => {
    const mesh = parseOBJ(`${TRIANGLE}vn 0 0 0\nf 1//1 2//1 3//1\n`);
    expect(Array.from(mesh.normals)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  it('resolves negative indices relative to the vertices defined so far', () => {
    const text = `v 9 9 9\n${TRIANGLE}f -3 -2 -1\nv 0 0 1\nf -4 -1 -3\n`;
    const mesh = parseOBJ(text);
    const p = Array.from(mesh.positions);
    expect(p.slice(0, 9)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 3, 1]);
    expect(p.slice(9)).toEqual([0, 0, 1]);
    const normals = parseOBJ(`${TRIANGLE}vn 0 0 1\nf 1//-1 2//-1 3//-1\n`).normals;
    expect(Array.from(normals)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  it('splits polygons into a fan from the first corner', () => {
    const mesh = parseOBJ('v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n');
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4]);
    expect(windingAgreement(mesh)).toBe(1);
  });

  it('skips comments, blank lines, vt, o, g, s, usemtl, mtllib and joins continued lines', () => {
    const text = [
      '# a comment', '', '   ', 'mtllib scene.mtl', 'o thing', 'g group', 's 1', 'usemtl red',
      'v 0 0 0 # inline comment', 'v 1 0 0 1', 'v 0 1 0 0.5 0.5 0.5', 'vt 0.5 0.5', 'l 1 2', 's off',
      'f 1 2 \\', '  3', 'f 1 \\  ', '3 2 \\', '\t',
    ].join('\r\n');
    const mesh = parseOBJ(text);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 1]);
    expect(Array.from(mesh.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  });

  it('reads number forms: signs, exponents, leading and trailing dots', () => {
    const mesh = parseOBJ('v -1e0 +.5 2.\nv 1E-1 0 0\nv 0 1 -0\nf 1 2 3\n');
    expect(Array.from(mesh.positions).map((x) => +x.toFixed(6) + 0)).toEqual([-1, 0.5, 2, 0.1, 0, 0, 0, 1, 0]);
  });

  it('uses 32-bit indices above 65535 vertices', () => {
    const lines = [];
    const n = 70000;
    for (let i = 0; i < n; i++) lines.push(`v ${i} ${i % 7} 0`);
    for (let i = 1; i + 2 <= n; i += 3) lines.push(`f ${i} ${i + 1} ${i + 2}`);
    const mesh = parseOBJ(lines.join('\n'));
    expect(mesh.indices).toBeInstanceOf(Uint32Array);
    expect(mesh.positions.length / 3).toBe(69999);
    expect(parseOBJ(`${TRIANGLE}f 1 2 3`).indices).toBeInstanceOf(Uint16Array);
  });

  it('parses public/models/pyramid.obj', () => {
    const text = readFileSync(new URL('../../public/models/pyramid.obj', import.meta.url), 'utf8');
    const mesh = parseOBJ(text);
    expectWellFormed(mesh);
    expect(mesh.positions.length / 3).toBe(5);
    expect(mesh.indices.length / 3).toBe(6);
    expect(computeBounds(mesh)).toEqual({ min: [-1, 0, -1], max: [1, 1.5, 1] });
    expect(windingAgreement(mesh)).toBe(1);
    // The apex's smooth normal points straight up; the base corners' lean out and not up (the
    // fan split of the base quad weighs two corners' base area twice, so those lean down).
    for (let v = 0; v < 5; v++) {
      const y = mesh.positions[v * 3 + 1];
      if (y > 0) expect(Array.from(mesh.normals.subarray(v * 3, v * 3 + 3)).map((x) => +x.toFixed(6) + 0)).toEqual([0, 1, 0]);
      else expect(mesh.normals[v * 3 + 1]).toBeLessThan(1e-6);
    }
  });
});

describe('parseOBJ: malformed input', () => {
  const cases: [string, string, number, string][] = [
    ['a bad number', `${TRIANGLE}v 1 x 2\nf 1 2 3`, 4, '"x" is not a finite number'],
    ['an infinite number', 'v 1 2 1e999\n', 1, '"1e999" is not a finite number'],
    ['a hexadecimal number', 'v 0x1 2 3\n', 1, '"0x1" is not a finite number'],
    ['too few coordinates', 'v 1 2\n', 1, 'v needs 3 numbers'],
    ['too many coordinates', 'v 1 2 3 4 5 6 7 8\n', 1, 'v needs 3 numbers'],
    ['a vn with 2 numbers', 'vn 0 1\n', 1, 'vn needs 3 numbers, got 2'],
    ['a face index past the end', `${TRIANGLE}f 1 2 4\n`, 4, 'vertex index 4 is out of range (3 vertices defined so far)'],
    ['a face index of 0', `${TRIANGLE}f 0 1 2\n`, 4, 'vertex index 0 is out of range'],
    ['a negative index too far back', `${TRIANGLE}\nf -1 -2 -4\n`, 5, 'vertex index -4 is out of range'],
    ['a forward reference', `v 0 0 0\nf 1 2 3\n${TRIANGLE}`, 2, 'vertex index 2 is out of range'],
    ['a normal index out of range', `${TRIANGLE}vn 0 0 1\nf 1//1 2//2 3//1\n`, 5, 'normal index 2 is out of range (1 normal defined so far)'],
    ['a face with 2 corners', `${TRIANGLE}f 1 2\n`, 4, 'a face needs at least 3 corners, got 2'],
    ['a corner with 4 parts', `${TRIANGLE}f 1/1/1/1 2 3\n`, 4, '"1/1/1/1" is not a corner'],
    ['a corner without its vertex', `${TRIANGLE}f /1 2 3\n`, 4, '"/1" has no valid vertex index'],
    ['an empty normal slot', `${TRIANGLE}f 1// 2 3\n`, 4, '"1//" has no valid normal index'],
    ['a bad texture index', `${TRIANGLE}f 1/a 2 3\n`, 4, '"a" is not a texture index'],
    ['an unknown statement', `${TRIANGLE}V 1 2 3\n`, 4, 'unknown statement "V"'],
  ];
  for (const [what, text, line, message] of cases) {
    it(`reports ${what} with its line number and text`, () => {
      const error = parseError(text);
      expect(error.message).toContain(`parseOBJ: line ${line}: ${message}`);
      const offending = text.split('\n')[line - 1].trim();
      expect(error.message).toContain(JSON.stringify(offending));
    });
  }

  it('reports input with no faces', () => {
    expect(parseError('').message).toContain('no faces (f statements) in 1 line of input');
    expect(parseError(`# only vertices\n${TRIANGLE}`).message).toContain('no faces (f statements) in 5 lines');
  });

  it('quotes long lines shortened', () => {
    const message = parseError(`v 1 2 ${'9'.repeat(200)}x\n`).message;
    expect(message).toContain('…');
    expect(message.length).toBeLessThan(400);
  });
});

describe('parseOBJ: limits', () => {
  it('rejects more v statements than maxVertices, at the line that passes it', () => {
    expect(parseOBJ(`${TRIANGLE}f 1 2 3`, { maxVertices: 3 }).positions.length).toBe(9);
    const error = parseError(`${TRIANGLE}v 1 1 1\nf 1 2 3`, { maxVertices: 3 });
    expect(error.message).toContain('line 4: more than maxVertices (3) v statements');
  });

  it('rejects faces that need more distinct vertices than maxVertices', () => {
    const text = `${TRIANGLE}vn 0 0 1\nvn 0 1 0\nvn 1 0 0\nf 1//1 2//1 3//1\nf 1//2 2//2 3//2\n`;
    expect(parseError(text, { maxVertices: 3 }).message).toContain('line 8: the faces use more than maxVertices (3) distinct vertices');
  });

  it('rejects input over maxBytes, counting UTF-8 bytes', () => {
    const text = `${TRIANGLE}f 1 2 3\n`;
    expect(() => parseOBJ(text, { maxBytes: text.length })).not.toThrow();
    expect(parseError(text, { maxBytes: text.length - 1 }).message).toContain('larger than maxBytes');
    const accented = `# é\n${text}`; // é is 2 bytes in UTF-8
    expect(() => parseOBJ(accented, { maxBytes: accented.length + 1 })).not.toThrow();
    expect(() => parseOBJ(accented, { maxBytes: accented.length })).toThrow('larger than maxBytes');
    const emoji = `# 🫖\n${text}`; // one code point, two UTF-16 units, 4 bytes
    expect(() => parseOBJ(emoji, { maxBytes: emoji.length + 2 })).not.toThrow();
    expect(() => parseOBJ(emoji, { maxBytes: emoji.length + 1 })).toThrow('larger than maxBytes');
  });

  it('rejects more triangles than maxTriangles, counting a polygon as its fan', () => {
    expect(parseOBJ(`${TRIANGLE}v 1 1 0\nf 1 2 4 3\n`, { maxTriangles: 2 }).indices.length).toBe(6);
    expect(parseError(`${TRIANGLE}v 1 1 0\nf 1 2 4 3\nf 1 2 3\n`, { maxTriangles: 2 }).message)
      .toContain('line 6: the faces make more than maxTriangles (2) triangles: "f 1 2 3"');
    expect(parseError(`${TRIANGLE}f 1 2 3 1 2\n`, { maxTriangles: 2 }).message).toContain('line 4: the faces make more than maxTriangles (2)');
  });

  it(`refuses "f 1 2 3" repeated 4 million times (32 MB) at the default cap of ${OBJ_DEFAULT_MAX_TRIANGLES} triangles`, () => {
    const text = `${TRIANGLE}${'f 1 2 3\n'.repeat(4_000_000)}`;
    expect(parseError(text).message).toContain(
      `line ${OBJ_DEFAULT_MAX_TRIANGLES + 4}: the faces make more than maxTriangles (${OBJ_DEFAULT_MAX_TRIANGLES}) triangles`);
  }, 120_000);

  it('refuses one face of 10 million corners at the corner that passes the cap', () => {
    const face = (corners: number) => `${TRIANGLE}f ${'1 2 3 '.repeat(corners / 3)}\n`;
    expect(parseError(face(10_000_000)).message).toContain(
      `line 4: the faces make more than maxTriangles (${OBJ_DEFAULT_MAX_TRIANGLES}) triangles: "f 1 2 3 1 2 3`);
    // Refused at the corner that passes the limit, before the rest of the face has arrived.
    const parser = new OBJParser({ maxVertices: 10, maxTriangles: 1000 });
    parser.push(`${TRIANGLE}f`);
    let pieces = 0;
    expect(() => {
      for (; pieces < 10_000; pieces++) parser.push(' 1 2 3 1 2 3 1 2 3 1'); // 10 corners a piece
    }).toThrow('line 4: the faces make more than maxTriangles (1000) triangles');
    expect(pieces).toBe(100); // corner 1002 (triangle 1001) ends in the 101st piece
  }, 120_000);

  it('rejects bad options and non-string input', () => {
    expect(() => parseOBJ(TRIANGLE, { maxTriangles: 0 })).toThrow('options.maxTriangles must be an integer');
    expect(() => parseOBJ(TRIANGLE, { maxVertices: 0 })).toThrow('options.maxVertices must be an integer');
    expect(() => parseOBJ(TRIANGLE, { maxBytes: -1 })).toThrow('options.maxBytes must be an integer');
    expect(() => parseOBJ(42 as unknown as string)).toThrow('expected the file\'s text as a string, got number');
  });
});

describe('parseOBJ: time linear in the input', () => {
  // Each "2x the input takes <= 2.5x the time" compares medians of 5 runs of inputs that take
  // milliseconds; the regular expressions and re-joined lines this replaced were quadratic.
  it('reads 160,000 lines ending in a backslash in well under a second (was 28 s)', () => {
    const text = `${TRIANGLE}f 1 2 3\n${'\\\n'.repeat(160_000)}`;
    expect(medianMs(() => parseOBJ(text), 3)).toBeLessThan(1000);
    expect(parseOBJ(text).indices.length).toBe(3);
  }, 120_000);

  it('continued lines: 2x the lines take at most 2.5x the time', () => {
    const blank = (n: number) => `${TRIANGLE}f 1 2 3\n${'\\\n'.repeat(n)}`;
    expect(doublingRatio(blank, (text) => parseOBJ(text), 500_000)).toBeLessThan(2.5);
    // One face continued over n + 2 lines: 3n + 2 corners, 3n triangles.
    const face = (n: number) => `${TRIANGLE}f 1 \\\n${'2 3 1 \\\n'.repeat(n)}2\n`;
    expect(parseOBJ(face(1000)).indices.length).toBe(3 * 1000 * 3);
    expect(doublingRatio(face, (text) => parseOBJ(text), 100_000)).toBeLessThan(2.5);
  }, 120_000);

  it('a long bad number: 80,000 digits are refused in milliseconds (was 13 s), quoted short', () => {
    const text = `v ${'1'.repeat(80_000)}x 0 0\n`;
    expect(medianMs(() => parseError(text), 3)).toBeLessThan(200);
    const message = parseError(text).message;
    expect(message).toContain('line 1: "111');
    expect(message).toContain('…" is not a finite number');
    expect(message.length).toBeLessThan(300);
  });

  it('long numbers: 2x the digits take at most 2.5x the time', () => {
    const bad = (n: number) => `v ${'1'.repeat(n)}x 0 0\n`;
    expect(doublingRatio(bad, (text) => parseError(text), 1_000_000)).toBeLessThan(2.5);
    const bigIndex = (n: number) => `${TRIANGLE}f 1 2 ${'3'.repeat(n)}x\n`;
    expect(doublingRatio(bigIndex, (text) => parseError(text), 1_000_000)).toBeLessThan(2.5);
    // Valid long numbers too: a long fraction is rounded as Number() rounds it.
    const long = (n: number) => `${TRIANGLE}v 0.${'3'.repeat(n)} 0 0\nf 1 2 4\n`;
    expect(parseOBJ(long(1000)).positions[6]).toBe(Math.fround(1 / 3));
    expect(doublingRatio(long, (text) => parseOBJ(text), 1_000_000)).toBeLessThan(2.5);
  }, 120_000);

  it('large valid files: 2x the vertices take at most 2.5x the time', () => {
    expect(doublingRatio((n) => gridOBJ(n).text, (text) => parseOBJ(text), 2_000_000, 3)).toBeLessThan(2.5);
  }, 120_000);
});

describe('OBJParser: text in pieces', () => {
  /** The mesh, or the message, parseOBJ gives for `text`. */
  const outcome = (parse: () => unknown) => {
    try {
      return JSON.stringify(parse(), (_key, value: unknown) => (ArrayBuffer.isView(value) ? Array.from(value as Float32Array) : value));
    } catch (error) {
      return (error as Error).message;
    }
  };
  const inPieces = (text: string, cuts: readonly number[]) => () => {
    const parser = new OBJParser({ maxVertices: 1000, maxTriangles: 1000 });
    let start = 0;
    for (const cut of [...cuts].sort((a, b) => a - b)) {
      parser.push(text.slice(start, Math.max(start, cut)));
      start = Math.max(start, cut);
    }
    parser.push(text.slice(start));
    return parser.finish();
  };

  it('gives the same mesh or message wherever the text is cut, CR LF pairs and continuations included', () => {
    const line = fc.constantFrom(
      'v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 1 1 0 1', 'vn 0 0 1', 'vt 0 0', 'f 1 2 3', 'f 1//1 2//1 3//1', 'f -3 -2 -1',
      'f 1 2 3 4', 'f 1 2 \\', '3', '# comment \\', '', '   ', 'g x', 'v 1 x 2', 'f 1 9 2', 'q', '\\',
    );
    const breaks = fc.constantFrom('\n', '\r\n', '\r');
    const text = fc.array(fc.tuple(line, breaks), { maxLength: 14 })
      .map((lines) => `v 0 0 0\nv 1 0 0\nv 0 1 0\n${lines.map(([l, b]) => l + b).join('')}`);
    fc.assert(fc.property(text, fc.array(fc.nat(200), { maxLength: 8 }), (obj, cuts) => {
      expect(outcome(inPieces(obj, cuts))).toBe(outcome(() => parseOBJ(obj, { maxVertices: 1000, maxTriangles: 1000 })));
    }), { numRuns: 1500 });
  });

  it('counts lines across pieces, a CR LF split between two pieces as one break', () => {
    const parser = new OBJParser({ maxVertices: 10, maxTriangles: 10 });
    for (const piece of ['v 0 0 0\r', '\nv 1 0 0\r', '\n', 'v 0 1 0\r\nf 1 2 3\r', '\nf 1 2 x']) parser.push(piece);
    expect(() => parser.finish()).toThrow('parseOBJ: line 5: "x" has no valid vertex index: "f 1 2 x".');
  });

  it('refuses more pieces after finish()', () => {
    const parser = new OBJParser({ maxVertices: 10, maxTriangles: 10 });
    parser.push(`${TRIANGLE}f 1 2 3`);
    expect(parser.finish().indices.length).toBe(3);
    expect(() => parser.push('f 1 2 3')).toThrow(PlanarMirrorError);
  });
});

describe('parseOBJ: fuzz', () => {
  const onlyPlanarMirrorErrors = (text: string) => {
    try {
      expectWellFormed(parseOBJ(text, { maxVertices: 1000 }));
    } catch (error) {
      if (!(error instanceof PlanarMirrorError)) throw error;
    }
  };

  it('throws nothing but PlanarMirrorError on arbitrary strings', () => {
    fc.assert(fc.property(fc.string({ maxLength: 200 }), onlyPlanarMirrorErrors), { numRuns: 500 });
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 200 }), onlyPlanarMirrorErrors), { numRuns: 300 });
  });

  it('throws nothing but PlanarMirrorError on OBJ-like token soup', () => {
    const token = fc.constantFrom(
      'v', 'vn', 'vt', 'f', 'o', 'g', '#', '\n', '\n', '\n', ' ', '\t', '\\', '1', '2', '3', '-1', '-2', '0',
      '0.5', '1e3', '1/1', '1//1', '2/2/2', '-1//-1', '/', '//', 'nan', '1e999', 'x', '3/1', '\r\n',
    );
    const soup = fc.array(token, { maxLength: 60 }).map((tokens) => tokens.join(' '));
    fc.assert(fc.property(soup, onlyPlanarMirrorErrors), { numRuns: 1500 });
  });

  it('parses any well-formed triangle list it is given', () => {
    const coordinate = fc.double({ min: -1e6, max: 1e6, noNaN: true });
    const arb = fc.integer({ min: 3, max: 20 }).chain((n) =>
      fc.tuple(
        fc.array(fc.tuple(coordinate, coordinate, coordinate), { minLength: n, maxLength: n }),
        fc.array(fc.tuple(fc.nat(n - 1), fc.nat(n - 1), fc.nat(n - 1)), { minLength: 1, maxLength: 30 }),
      ));
    fc.assert(fc.property(arb, ([vertices, faces]) => {
      const text = [
        ...vertices.map((v) => `v ${v.join(' ')}`),
        ...faces.map((f) => `f ${f.map((i) => i + 1).join(' ')}`),
      ].join('\n');
      const mesh = parseOBJ(text);
      expectWellFormed(mesh);
      expect(mesh.indices.length).toBe(faces.length * 3);
    }), { numRuns: 200 });
  });
});
