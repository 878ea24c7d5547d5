import { ClearValues } from './clear-values.js';
import { FaceState } from './face-state.js';
import type { RenderState } from './render-state.js';

/**
 * The one place GL state changes happen. Every setter compares with the cached value first
 * (OGL, three.js's WebGLState), so passes can declare their full state without paying for it.
 * After a context restore, {@link reset} forgets the cache so every value is set again.
 */
export class GLState {
  /** GL calls that were actually made (the rest were answered from the cache). */
  stateChanges = 0;

  private depthTest: boolean | null = null;
  private depthFunc = -1;
  private depthWrite: boolean | null = null;
  private depthAtFar: boolean | null = null;
  private colorWrite: boolean | null = null;
  private blend: boolean | null = null;
  private blendSrc = -1;
  private blendDst = -1;
  private stencilTest: boolean | null = null;
  private stencilFunc = -1;
  private stencilRef = -1;
  private stencilFail = -1;
  private stencilDepthFail = -1;
  private stencilPass = -1;
  private polygonOffset: boolean | null = null;
  private scissor: boolean | null = null;
  private readonly scissorBox = new Int32Array([-1, -1, -1, -1]);
  private readonly viewportBox = new Int32Array([-1, -1, -1, -1]);
  private program: WebGLProgram | null = null;
  private vertexArray: WebGLVertexArrayObject | null = null;
  private framebuffer: WebGLFramebuffer | null | undefined = undefined;
  private readonly textures: (WebGLTexture | null | undefined)[] = [];
  private activeUnit = -1;
  private readonly clearValues: ClearValues;
  private readonly faces: FaceState;

  constructor(readonly gl: WebGL2RenderingContext) {
    this.clearValues = new ClearValues(gl);
    this.faces = new FaceState(gl);
  }

  /** Forgets every cached value (after a context restore or foreign GL calls). */
  reset(): void {
    this.depthTest = this.depthWrite = this.depthAtFar = this.colorWrite = null;
    this.blend = this.stencilTest = this.scissor = this.polygonOffset = null;
    this.faces.reset();
    this.depthFunc = this.blendSrc = this.blendDst = -1;
    this.stencilFunc = this.stencilRef = this.stencilFail = this.stencilDepthFail = this.stencilPass = -1;
    this.scissorBox.fill(-1);
    this.viewportBox.fill(-1);
    this.program = this.vertexArray = null;
    this.framebuffer = undefined;
    this.textures.length = 0;
    this.activeUnit = -1;
    this.clearValues.reset();
  }

  /** Applies a declared render state, with `stencilRef` for its stencil function. */
  apply(state: RenderState, stencilRef = 0): void {
    const gl = this.gl;
    if (this.depthTest !== state.depthTest) {
      if (state.depthTest) gl.enable(gl.DEPTH_TEST);
      else gl.disable(gl.DEPTH_TEST);
      this.depthTest = state.depthTest;
      this.stateChanges++;
    }
    if (this.depthFunc !== state.depthFunc) {
      gl.depthFunc(state.depthFunc);
      this.depthFunc = state.depthFunc;
      this.stateChanges++;
    }
    if (this.depthWrite !== state.depthWrite) {
      gl.depthMask(state.depthWrite);
      this.depthWrite = state.depthWrite;
      this.stateChanges++;
    }
    if (this.depthAtFar !== state.depthAtFar) {
      gl.depthRange(state.depthAtFar ? 1 : 0, 1);
      this.depthAtFar = state.depthAtFar;
      this.stateChanges++;
    }
    if (this.colorWrite !== state.colorWrite) {
      const on = state.colorWrite;
      gl.colorMask(on, on, on, on);
      this.colorWrite = on;
      this.stateChanges++;
    }
    this.stateChanges += this.faces.applyPass(state.cullBackFaces);
    if (this.blend !== state.blend) {
      if (state.blend) gl.enable(gl.BLEND);
      else gl.disable(gl.BLEND);
      this.blend = state.blend;
      this.stateChanges++;
    }
    if (state.blend && (this.blendSrc !== state.blendSrc || this.blendDst !== state.blendDst)) {
      // Alpha composites "over" so an opaque canvas stays opaque under blended surfaces.
      gl.blendFuncSeparate(state.blendSrc, state.blendDst, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      this.blendSrc = state.blendSrc;
      this.blendDst = state.blendDst;
      this.stateChanges++;
    }
    if (this.polygonOffset !== state.polygonOffset) {
      if (state.polygonOffset) {
        gl.enable(gl.POLYGON_OFFSET_FILL);
        gl.polygonOffset(2, 4);
      } else gl.disable(gl.POLYGON_OFFSET_FILL);
      this.polygonOffset = state.polygonOffset;
      this.stateChanges++;
    }
    if (this.stencilTest !== state.stencilTest) {
      if (state.stencilTest) gl.enable(gl.STENCIL_TEST);
      else gl.disable(gl.STENCIL_TEST);
      this.stencilTest = state.stencilTest;
      this.stateChanges++;
    }
    if (!state.stencilTest) return;
    if (this.stencilFunc !== state.stencilFunc || this.stencilRef !== stencilRef) {
      gl.stencilFunc(state.stencilFunc, stencilRef, 0xff);
      this.stencilFunc = state.stencilFunc;
      this.stencilRef = stencilRef;
      this.stateChanges++;
    }
    if (
      this.stencilFail !== state.stencilFail ||
      this.stencilDepthFail !== state.stencilDepthFail ||
      this.stencilPass !== state.stencilPass
    ) {
      gl.stencilOp(state.stencilFail, state.stencilDepthFail, state.stencilPass);
      this.stencilFail = state.stencilFail;
      this.stencilDepthFail = state.stencilDepthFail;
      this.stencilPass = state.stencilPass;
      this.stateChanges++;
    }
  }

  /**
   * For one draw's material: double-sided lifts the pass's back-face culling, single-sided
   * keeps what the pass declared. The next {@link apply} starts single-sided again.
   */
  setDoubleSided(doubleSided: boolean): void {
    this.stateChanges += this.faces.setDoubleSided(doubleSided);
  }

  /** Counter-clockwise front faces normally; clockwise under an odd number of reflections. */
  setFrontFaceClockwise(clockwise: boolean): void {
    this.stateChanges += this.faces.setPassClockwise(clockwise);
  }

  /**
   * For one draw's model matrix: one that mirrors (a negative determinant, as a negative
   * scale gives) turns the pass's winding over, as glTF and three.js do, so the front faces
   * of a mirrored mesh stay front faces. The next {@link apply} restores the pass's winding.
   */
  setMirroredModel(mirrored: boolean): void {
    this.stateChanges += this.faces.setMirroredModel(mirrored);
  }

  /** Restricts drawing to a rectangle in framebuffer pixels, or lifts the restriction (null). */
  setScissor(x: number, y: number, width: number, height: number): void {
    const gl = this.gl;
    if (this.scissor !== true) {
      gl.enable(gl.SCISSOR_TEST);
      this.scissor = true;
      this.stateChanges++;
    }
    if (!replaceBox(this.scissorBox, x, y, width, height)) return;
    gl.scissor(x, y, width, height);
    this.stateChanges++;
  }

  disableScissor(): void {
    if (this.scissor === false) return;
    this.gl.disable(this.gl.SCISSOR_TEST);
    this.scissor = false;
    this.stateChanges++;
  }

  setViewport(x: number, y: number, width: number, height: number): void {
    if (!replaceBox(this.viewportBox, x, y, width, height)) return;
    this.gl.viewport(x, y, width, height);
    this.stateChanges++;
  }

  useProgram(program: WebGLProgram | null): void {
    if (this.program === program) return;
    this.gl.useProgram(program);
    this.program = program;
    this.stateChanges++;
  }

  bindVertexArray(vertexArray: WebGLVertexArrayObject | null): void {
    if (this.vertexArray === vertexArray) return;
    this.gl.bindVertexArray(vertexArray);
    this.vertexArray = vertexArray;
    this.stateChanges++;
  }

  /**
   * Where the frame being drawn goes: the canvas (null) or a renderer's multisampled view
   * target. Passes that draw elsewhere (shadow maps, the gloss pyramid) come back with {@link bindView}.
   */
  viewFramebuffer: WebGLFramebuffer | null = null;

  /** Binds the frame's framebuffer ({@link viewFramebuffer}). */
  bindView(): void {
    this.bindFramebuffer(this.viewFramebuffer);
  }

  bindFramebuffer(framebuffer: WebGLFramebuffer | null): void {
    if (this.framebuffer === framebuffer) return;
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, framebuffer);
    this.framebuffer = framebuffer;
    this.stateChanges++;
  }

  /**
   * Copies (and resolves, from a multisampled buffer) the rectangle x, y, w, h of `read` into
   * the same rectangle of `draw` (a resolve needs equal rectangles), then leaves `draw` bound.
   * The scissor test clips blits: the caller lifts it first.
   */
  blitFramebuffer(read: WebGLFramebuffer | null, draw: WebGLFramebuffer | null, x: number, y: number, width: number, height: number, mask: number): void {
    const gl = this.gl;
    this.bindFramebuffer(draw);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read);
    gl.blitFramebuffer(x, y, x + width, y + height, x, y, x + width, y + height, mask, gl.NEAREST);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, draw);
    this.stateChanges += 2;
  }

  bindTexture(unit: number, target: number, texture: WebGLTexture | null): void {
    if (this.textures[unit] === texture) return;
    const gl = this.gl;
    if (this.activeUnit !== unit) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      this.activeUnit = unit;
    }
    gl.bindTexture(target, texture);
    this.textures[unit] = texture;
    this.stateChanges++;
  }

  /**
   * Binds `texture` on `unit` (0 unless it is to stay bound on its own) and makes that unit
   * active: uploads and mipmap generation act on the active unit, which {@link bindTexture}
   * leaves as it was for a texture already bound.
   */
  bindTextureForUpload(target: number, texture: WebGLTexture, unit = 0): void {
    if (this.activeUnit !== unit) this.gl.activeTexture(this.gl.TEXTURE0 + unit);
    this.activeUnit = unit;
    this.bindTexture(unit, target, texture);
  }

  // Clears obey the write masks and the scissor test: callers apply a pass that writes what is
  // cleared (CLEAR_PASS, SHADOW_PASS) and lift or set the scissor first.

  /** Clears the bound framebuffer's colour to (r, g, b, a), its depth to 1 and its stencil to 0. */
  clearAll(r: number, g: number, b: number, a: number): void {
    const values = this.clearValues;
    if (values.setColor(r, g, b, a)) this.stateChanges++;
    if (values.setDepth(1)) this.stateChanges++;
    if (values.setStencil(0)) this.stateChanges++;
    this.gl.clear(this.gl.COLOR_BUFFER_BIT | this.gl.DEPTH_BUFFER_BIT | this.gl.STENCIL_BUFFER_BIT);
  }

  /** Clears the bound framebuffer's depth to 1 (far), nothing else. */
  clearDepth(): void {
    if (this.clearValues.setDepth(1)) this.stateChanges++;
    this.gl.clear(this.gl.DEPTH_BUFFER_BIT);
  }

  /**
   * Clears one colour attachment of the bound framebuffer, draw buffer `drawBuffer`, to `rgba`
   * (clearBufferfv: its own value, whatever the clear colour; a float or normalized buffer).
   */
  clearColorBuffer(drawBuffer: number, rgba: Float32Array): void {
    this.gl.clearBufferfv(this.gl.COLOR, drawBuffer, rgba);
  }

  /** Forgets a deleted object, so a recycled handle is bound again. */
  forget(object: WebGLProgram | WebGLVertexArrayObject | WebGLTexture | WebGLFramebuffer): void {
    if (this.program === object) this.program = null;
    if (this.vertexArray === object) this.vertexArray = null;
    if (this.framebuffer === object) this.framebuffer = undefined;
    for (let i = 0; i < this.textures.length; i++) if (this.textures[i] === object) this.textures[i] = undefined;
  }
}

/** Writes the rectangle into `box`; false when it held it already (nothing to set). */
function replaceBox(box: Int32Array, x: number, y: number, width: number, height: number): boolean {
  if (box[0] === x && box[1] === y && box[2] === width && box[3] === height) return false;
  box[0] = x;
  box[1] = y;
  box[2] = width;
  box[3] = height;
  return true;
}
