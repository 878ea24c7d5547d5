import { PlanarMirrorError } from '../../errors.js';
import { isInteger, isSpace, parseDecimal } from '../../text/decimal-syntax.js';
import { GrowableArray } from '../../geometry/growable-array.js';
import type { MeshData } from '../../geometry/mesh-data.js';
import { buildOBJMeshInSteps } from './obj-mesh.js';

/** The limits an `OBJParser` enforces while it reads (validated by the caller). */
export interface OBJLimits {
  /** Most `v` (and `vn`) statements, and most distinct vertices in the result. */
  readonly maxVertices: number;
  /** Most triangles after polygons are split into fans. */
  readonly maxTriangles: number;
}

// Statements of the OBJ format that a triangle mesh does not need: accepted and skipped.
const IGNORED = new Set([
  'vt', 'vp', 'o', 'g', 's', 'usemtl', 'mtllib', 'l', 'p', 'mg', 'cstype', 'deg', 'bmat', 'step',
  'curv', 'curv2', 'surf', 'parm', 'trim', 'hole', 'scrv', 'sp', 'end', 'con', 'bevel', 'c_interp',
  'd_interp', 'lod', 'usemap', 'maplib', 'shadow_obj', 'trace_obj', 'ctech', 'stech', 'call', 'csh',
]);
const MAX_QUOTED = 80;
const LF = 0x0a;
const CR = 0x0d;
const HASH = 0x23;
const BACKSLASH = 0x5c;
const SLASH = 0x2f;
const MINUS = 0x2d;
const LOWER_F = 0x66;
const LOWER_N = 0x6e;
const LOWER_T = 0x74;
const LOWER_V = 0x76;

// What the statement being read is.
const NONE = 0;
const VERTEX = 1;
const NORMAL = 2;
const FACE = 3;
const SKIPPED = 4;
const UNKNOWN = -1;

/**
 * Reads Wavefront OBJ text given in pieces of any size, split anywhere (inside a token, a line
 * or a CR LF pair), in time linear in its length: each character is looked at once or twice,
 * tokens are handled as they complete (a statement continued with `\` over 160,000 lines is never
 * re-joined, and one line is never held whole), and every face corner is counted against
 * `maxTriangles` as it comes, so a face of 10 million corners is refused at the first corner past
 * the limit. A malformed statement is reported when its line ends, quoting its start.
 * See `parseOBJ` for the format read.
 */
export class OBJParser {
  private readonly positions = new GrowableArray(Float64Array);
  private readonly normals = new GrowableArray(Float64Array);
  private readonly cornerV = new GrowableArray(Int32Array);
  private readonly cornerN = new GrowableArray(Int32Array);
  private readonly triangleLine = new GrowableArray(Int32Array);
  private allCornersHaveNormals = true;
  /** A token cut by the end of a piece: it goes on in the next one. */
  private readonly carry: string[] = [];
  /** The last piece ended with CR: a LF that starts the next one belongs to it. */
  private skipLineFeed = false;
  private inComment = false;
  /** Line breaks read so far. */
  private breaks = 0;
  /** The last line ended with `\`: the statement goes on. */
  private continuing = false;
  private statementLine = 1;
  /** A token ending in `\`: a continuation if it is the line's last, else part of the statement. */
  private backslashText = '';
  private backslashStart = -1;
  private backslashEnd = 0;
  /** The statement's first tokens, where they are in the text: quoted (only) in messages. */
  private readonly quotedText: string[] = [];
  private readonly quotedStart: number[] = [];
  private readonly quotedEnd: number[] = [];
  private quotedCount = 0;
  private quotedLength = 0;
  /** What is wrong with the statement, reported when its line ends (so the quote is whole). */
  private problem: string | null = null;
  private kind = NONE;
  private tokenCount = 0;
  /** A v or vn statement's first 7 numbers, and its first token that is not one. */
  private readonly numbers = new Float64Array(7);
  private badNumber: string | null = null;
  /** A face's first two corners, where they are in the text: read when the third comes. */
  private readonly heldText = ['', ''];
  private readonly heldStart = [0, 0];
  private readonly heldEnd = [0, 0];
  private faceCorners = 0;
  private firstV = 0;
  private firstN = 0;
  private previousV = 0;
  private previousN = 0;
  private finished = false;

  constructor(private readonly limits: OBJLimits) {}

  /** Reads the next piece of the text. */
  push(text: string): void {
    if (this.finished) throw new PlanarMirrorError('parseOBJ: push() after finish().');
    const length = text.length;
    let i = 0;
    if (this.skipLineFeed && length > 0) {
      this.skipLineFeed = false;
      if (text.charCodeAt(0) === LF) i = 1;
    }
    while (i < length) {
      const c = text.charCodeAt(i);
      if (this.inComment && c !== LF && c !== CR) {
        i++;
      } else if (c !== HASH && !isSpace(c)) {
        const start = i;
        for (i++; i < length; i++) {
          const d = text.charCodeAt(i);
          if (d === HASH || isSpace(d)) break;
        }
        if (i === length) {
          this.carry.push(start === 0 ? text : text.slice(start));
        } else if (this.carry.length > 0) {
          this.carry.push(text.slice(start, i));
          this.flushCarry();
        } else {
          this.token(text, start, i);
        }
      } else {
        if (this.carry.length > 0) this.flushCarry();
        i++;
        if (c === HASH) {
          this.inComment = true;
        } else if (c === LF || c === CR) {
          this.inComment = false;
          this.endLine();
          if (c === CR) {
            if (i === length) this.skipLineFeed = true;
            else if (text.charCodeAt(i) === LF) i++;
          }
        }
      }
    }
  }

  /**
   * Reads the last line and builds the mesh.
   * @throws PlanarMirrorError for a malformed last statement, no faces, or too many vertices
   */
  finish(): MeshData {
    const steps = this.finishInSteps();
    for (;;) {
      const step = steps.next();
      if (step.done === true) return step.value;
    }
  }

  /**
   * {@link finish} as a generator that pauses every few milliseconds of work (a million-corner
   * mesh takes a few hundred), for a caller that gives the page a turn between steps.
   */
  *finishInSteps(): Generator<void, MeshData> {
    if (this.finished) throw new PlanarMirrorError('parseOBJ: finish() called twice.');
    this.finished = true;
    if (this.carry.length > 0) this.flushCarry();
    this.endLine();
    if (this.continuing) this.endStatement(); // a `\` on the last line joins nothing
    if (this.cornerV.length === 0) {
      throw new PlanarMirrorError(`parseOBJ: no faces (f statements) in ${this.breaks} line`
        + `${this.breaks === 1 ? '' : 's'} of input.`);
    }
    return yield* buildOBJMeshInSteps({
      positions: this.positions.values,
      normals: this.normals.values,
      cornerV: this.cornerV.values,
      cornerN: this.allCornersHaveNormals ? this.cornerN.values : null,
      triangleLine: this.triangleLine.values,
    }, this.limits.maxVertices);
  }

  private flushCarry(): void {
    const token = this.carry.join('');
    this.carry.length = 0;
    this.token(token, 0, token.length);
  }

  /** A whole token, `text[start, end)`. */
  private token(text: string, start: number, end: number): void {
    if (this.quotedLength <= MAX_QUOTED) {
      // Stored by index, not pushed: the arrays keep their storage from statement to statement.
      const k = this.quotedCount++;
      this.quotedText[k] = text;
      this.quotedStart[k] = start;
      this.quotedEnd[k] = end;
      this.quotedLength += end - start + 1;
    }
    if (this.backslashStart >= 0) {
      // Not the line's last: the backslash is part of the token (and makes it malformed).
      const held = this.backslashStart;
      this.backslashStart = -1;
      this.read(this.backslashText, held, this.backslashEnd);
    }
    if (text.charCodeAt(end - 1) === BACKSLASH) {
      this.backslashText = text;
      this.backslashStart = start;
      this.backslashEnd = end;
    } else {
      this.read(text, start, end);
    }
  }

  private endLine(): void {
    this.breaks++;
    const continued = this.backslashStart >= 0;
    if (continued) {
      // The line's last token ends in `\`: without it, it is the statement's last token so far.
      const start = this.backslashStart;
      this.backslashStart = -1;
      if (this.backslashEnd - 1 > start) this.read(this.backslashText, start, this.backslashEnd - 1);
    }
    this.continuing = continued;
    if (!continued) {
      this.endStatement();
      this.statementLine = this.breaks + 1;
    }
  }

  /** One token of the statement, `text[start, end)`. */
  private read(text: string, start: number, end: number): void {
    if (this.problem !== null) return;
    const n = this.tokenCount++;
    if (n === 0) {
      this.kind = statementKind(text, start, end);
      if (this.kind === UNKNOWN) {
        this.problem = `unknown statement ${quote(text.slice(start, end))} (read: v, vn, f; skipped: vt, o, `
          + 'g, s, usemtl, mtllib and the rest of the format)';
      }
    } else if (this.kind === FACE) {
      // The first two corners wait for the third, so that "f 1 x" is reported as too short.
      if (n <= 2) {
        this.heldText[n - 1] = text;
        this.heldStart[n - 1] = start;
        this.heldEnd[n - 1] = end;
        return;
      }
      if (n === 3) {
        for (let k = 0; k < 2; k++) this.readCorner(this.heldText[k], this.heldStart[k], this.heldEnd[k]);
        this.heldText[0] = this.heldText[1] = '';
      }
      this.readCorner(text, start, end);
    } else if (this.kind !== SKIPPED && n <= 7) {
      // v and vn: the count is checked first, when the statement ends; then the numbers.
      const value = parseDecimal(text, start, end);
      if (!Number.isFinite(value) && this.badNumber === null) this.badNumber = text.slice(start, end);
      this.numbers[n - 1] = value;
    }
  }

  /** One face corner, `v`, `v/vt`, `v//vn` or `v/vt/vn`; past the second, it closes a triangle. */
  private readCorner(text: string, start: number, end: number): void {
    if (this.problem !== null) return;
    let slash1 = -1;
    let slash2 = -1;
    for (let i = start; i < end; i++) {
      if (text.charCodeAt(i) !== SLASH) continue;
      if (slash1 < 0) slash1 = i;
      else if (slash2 < 0) slash2 = i;
      else {
        this.problem = `${quote(text.slice(start, end))} is not a corner (v, v/vt, v//vn or v/vt/vn)`;
        return;
      }
    }
    const v = this.readIndex(text, start, slash1 < 0 ? end : slash1, this.positions.length / 3, 'vertex', start, end);
    if (slash1 >= 0 && v >= 0) {
      const textureEnd = slash2 < 0 ? end : slash2;
      if (textureEnd > slash1 + 1 && !isInteger(text, slash1 + 1, textureEnd)) {
        this.problem = `${quote(text.slice(slash1 + 1, textureEnd))} is not a texture index`;
      }
    }
    let normal = -1;
    if (slash2 >= 0) normal = this.readIndex(text, slash2 + 1, end, this.normals.length / 3, 'normal', start, end);
    else this.allCornersHaveNormals = false;
    if (this.problem !== null) return;

    if (this.faceCorners === 0) {
      this.firstV = v;
      this.firstN = normal;
    } else if (this.faceCorners >= 2) {
      // A fan from the first corner keeps the polygon's winding.
      if (this.triangleLine.length >= this.limits.maxTriangles) {
        this.fail(`the faces make more than maxTriangles (${this.limits.maxTriangles}) triangles`);
      }
      this.cornerV.push3(this.firstV, this.previousV, v);
      this.cornerN.push3(this.firstN, this.previousN, normal);
      this.triangleLine.push(this.statementLine);
    }
    this.previousV = v;
    this.previousN = normal;
    this.faceCorners++;
  }

  /**
   * A 1-based or negative (relative to the `count` defined so far) index as a 0-based one;
   * -1 (and the problem noted) when it is not a valid one.
   */
  private readIndex(
    text: string, start: number, end: number, count: number, what: string, cornerStart: number, cornerEnd: number,
  ): number {
    if (this.problem !== null) return -1;
    if (!isInteger(text, start, end)) {
      this.problem = `${quote(text.slice(cornerStart, cornerEnd))} has no valid ${what} index`;
      return -1;
    }
    const negative = text.charCodeAt(start) === MINUS;
    let magnitude = 0;
    for (let i = isDigitAt(text, start) ? start : start + 1; i < end; i++) {
      magnitude = magnitude * 10 + (text.charCodeAt(i) - 0x30);
    }
    const resolved = negative ? count - magnitude : magnitude - 1;
    if (magnitude === 0 || resolved < 0 || resolved >= count) {
      const plural = what === 'vertex' ? 'vertices' : `${what}s`;
      this.problem = `${what} index ${clip(text.slice(start, end))} is out of range `
        + `(${count} ${count === 1 ? what : plural} defined so far)`;
      return -1;
    }
    return resolved;
  }

  private endStatement(): void {
    if (this.problem !== null) this.fail(this.problem);
    const kind = this.kind;
    const count = this.tokenCount - 1;
    if (kind === VERTEX || kind === NORMAL) {
      const isNormal = kind === NORMAL;
      if (isNormal ? count !== 3 : count < 3 || count > 7) {
        this.fail(isNormal
          ? `vn needs 3 numbers, got ${count}`
          : `v needs 3 numbers (up to 7 with w or a colour), got ${count}`);
      }
      const target = isNormal ? this.normals : this.positions;
      if (target.length / 3 >= this.limits.maxVertices) {
        this.fail(`more than maxVertices (${this.limits.maxVertices}) ${isNormal ? 'vn' : 'v'} statements`);
      }
      if (this.badNumber !== null) this.fail(`${quote(this.badNumber)} is not a finite number`);
      // w and colours are checked and dropped.
      target.push3(this.numbers[0], this.numbers[1], this.numbers[2]);
    } else if (kind === FACE && count < 3) {
      this.fail(`a face needs at least 3 corners, got ${count}`);
    }
    this.kind = NONE;
    this.tokenCount = 0;
    this.badNumber = null;
    this.faceCorners = 0;
    this.quotedCount = 0;
    this.quotedLength = 0;
  }

  private fail(problem: string): never {
    const tokens: string[] = [];
    for (let k = 0; k < this.quotedCount; k++) {
      tokens.push(this.quotedText[k].slice(this.quotedStart[k], this.quotedEnd[k]));
    }
    throw new PlanarMirrorError(`parseOBJ: line ${this.statementLine}: ${problem}: ${quote(tokens.join(' '))}.`);
  }
}

/** What the statement whose keyword is `text[start, end)` is. */
function statementKind(text: string, start: number, end: number): number {
  const c0 = text.charCodeAt(start);
  if (end - start === 1) {
    if (c0 === LOWER_V) return VERTEX;
    if (c0 === LOWER_F) return FACE;
  } else if (end - start === 2 && c0 === LOWER_V) {
    const c1 = text.charCodeAt(start + 1);
    if (c1 === LOWER_N) return NORMAL;
    if (c1 === LOWER_T) return SKIPPED;
  }
  return IGNORED.has(text.slice(start, end)) ? SKIPPED : UNKNOWN;
}

function isDigitAt(text: string, i: number): boolean {
  const c = text.charCodeAt(i);
  return c >= 0x30 && c <= 0x39;
}

function clip(text: string): string {
  return text.length > MAX_QUOTED ? `${text.slice(0, MAX_QUOTED)}…` : text;
}

function quote(text: string): string {
  return JSON.stringify(clip(text));
}
