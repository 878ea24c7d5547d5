import { GL_CCW, GL_CW } from './gl-constants.js';

/**
 * Which faces a draw keeps, for {@link GLState}: back-face culling as the pass declares it,
 * lifted for a double-sided material; the front faces' winding as the pass sets it
 * (clockwise under an odd number of reflections), turned over for a model matrix that
 * mirrors. Each setter compares with the cached value and says whether it made a GL call.
 */
export class FaceState {
  private cull: boolean | null = null;
  /** The last applied pass's culling, before a double-sided draw lifted it. */
  private passCull = true;
  private frontFaceCW: boolean | null = null;
  /** The pass's winding, before a mirroring model turned it. */
  private passClockwise = false;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  /** Forgets the cached GL values (the pass's choices are kept). */
  reset(): void {
    this.cull = this.frontFaceCW = null;
  }

  /** A pass's state: its culling, and its winding (a mirroring draw before may have turned it). */
  applyPass(cullBackFaces: boolean): number {
    this.passCull = cullBackFaces;
    return this.setCulling(cullBackFaces) + this.setFrontFace(this.passClockwise);
  }

  setDoubleSided(doubleSided: boolean): number {
    return this.setCulling(this.passCull && !doubleSided);
  }

  setPassClockwise(clockwise: boolean): number {
    this.passClockwise = clockwise;
    return this.setFrontFace(clockwise);
  }

  setMirroredModel(mirrored: boolean): number {
    return this.setFrontFace(this.passClockwise !== mirrored);
  }

  private setCulling(on: boolean): number {
    if (this.cull === on) return 0;
    if (on) this.gl.enable(this.gl.CULL_FACE);
    else this.gl.disable(this.gl.CULL_FACE);
    this.cull = on;
    return 1;
  }

  private setFrontFace(clockwise: boolean): number {
    if (this.frontFaceCW === clockwise) return 0;
    this.gl.frontFace(clockwise ? GL_CW : GL_CCW);
    this.frontFaceCW = clockwise;
    return 1;
  }
}
