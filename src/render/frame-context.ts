import { mat4, vec3, type ReadonlyMat4, type ReadonlyVec4 } from 'gl-matrix';
import { KEEP_ALL_PLANE } from '../math/plane.js';
import type { GLDevice } from '../gl/gl-device.js';
import type { Program } from '../gl/program.js';
import type { DrawContext, PassKind } from '../scene/draw-context.js';
import type { LitProgram } from '../scene/lit-program.js';


/** The renderer's one mutable {@link DrawContext}, re-pointed at each pass (no per-frame objects). */
export class FrameContext implements DrawContext {
  pass: PassKind = 'color';
  depth = 0;
  viewProjection: ReadonlyMat4 = mat4.create();
  reflection: ReadonlyMat4 = mat4.create();
  clipPlane: ReadonlyVec4 = KEEP_ALL_PLANE;
  readonly cameraPosition = vec3.create();
  readonly lightDirection = vec3.create();
  readonly up = vec3.fromValues(0, 1, 0);
  shadowMatrix: ReadonlyMat4 = mat4.create();
  shadowMap: WebGLTexture | null = null;
  shadows = true;
  passSerial = 0;
  pixelRadius = Infinity;

  constructor(
    readonly device: GLDevice,
    readonly lit: LitProgram,
    readonly depthProgram: Program,
  ) {}

  beginPass(pass: PassKind, depth: number, viewProjection: ReadonlyMat4, reflection: ReadonlyMat4): void {
    this.pass = pass;
    this.depth = depth;
    this.viewProjection = viewProjection;
    this.reflection = reflection;
    this.clipPlane = KEEP_ALL_PLANE;
    this.pixelRadius = Infinity;
    this.passSerial++;
  }
}
