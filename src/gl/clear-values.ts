/**
 * The clear colour, depth and stencil a context holds, cached as GLState caches its other state
 * (NaN, -1: unknown, after a reset or a foreign draw that may have set its own). Each setter
 * calls GL only for a value that differs, and says whether it did (GLState counts the changes).
 */
export class ClearValues {
  private readonly color = new Float64Array([NaN, NaN, NaN, NaN]);
  private depth = NaN;
  private stencil = -1;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  reset(): void {
    this.color.fill(NaN);
    this.depth = NaN;
    this.stencil = -1;
  }

  setColor(r: number, g: number, b: number, a: number): boolean {
    const c = this.color;
    if (c[0] === r && c[1] === g && c[2] === b && c[3] === a) return false;
    this.gl.clearColor(r, g, b, a);
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = a;
    return true;
  }

  setDepth(depth: number): boolean {
    if (this.depth === depth) return false;
    this.gl.clearDepth(depth);
    this.depth = depth;
    return true;
  }

  setStencil(stencil: number): boolean {
    if (this.stencil === stencil) return false;
    this.gl.clearStencil(stencil);
    this.stencil = stencil;
    return true;
  }
}
