import { mat3, type ReadonlyMat4, type ReadonlyVec3, type ReadonlyVec4 } from 'gl-matrix';
import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { KEEP_ALL_PLANE, keepsAll } from '../math/plane.js';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import { LIT_FRAGMENT, LIT_FRAGMENT_DISCARD, LIT_VERTEX } from '../shaders/lit-shader.js';
import type { DrawContext } from './draw-context.js';

/**
 * The light rig of the lit shader: a hemisphere light (sky and ground colours, linear RGB,
 * times `hemisphereIntensity`) and the directional light (white times `directionalIntensity`,
 * also scaling the specular highlight).
 */
export interface LightingSettings {
  sky: [number, number, number];
  ground: [number, number, number];
  hemisphereIntensity: number;
  directionalIntensity: number;
}

/** The default rig (the values the shader always used). */
export function defaultLighting(): LightingSettings {
  return { sky: [0.4, 0.4, 0.44], ground: [0.08, 0.08, 0.08], hemisphereIntensity: 1, directionalIntensity: 1.6 };
}

const normalMatrix = mat3.create();

/** Material values for one lit draw. */
export interface LitMaterial {
  /** Linear RGB colour. */
  readonly color: ReadonlyVec3;
  readonly opacity: number;
  readonly specular: ReadonlyVec3;
  readonly shininess: number;
  readonly fresnel: boolean;
  /**
   * Whether this draw honours the pass's discard plane. Every built-in draw does, mirror
   * surfaces and panels included: the plane is that of the mirror the pass is seen through,
   * and any other mirror may reach behind it.
   */
  readonly clipped: boolean;
}

/** One compiled variant of the lit program, with its per-draw uniform locations. */
class LitVariant {
  uploadedPass = -1;
  uploadedContext: DrawContext | null = null;
  readonly model: WebGLUniformLocation | null;
  readonly normal: WebGLUniformLocation | null;
  readonly color: WebGLUniformLocation | null;
  readonly specular: WebGLUniformLocation | null;
  readonly shininess: WebGLUniformLocation | null;
  readonly fresnel: WebGLUniformLocation | null;
  readonly clipPlane: WebGLUniformLocation | null;

  constructor(
    device: GLDevice,
    readonly program: Program,
  ) {
    const p = program;
    this.model = p.uniform('uModel');
    this.normal = p.uniform('uNormalMatrix');
    this.color = p.uniform('uColor');
    this.specular = p.uniform('uSpecular');
    this.shininess = p.uniform('uShininess');
    this.fresnel = p.uniform('uFresnel');
    this.clipPlane = p.uniform('uClipPlane');
    p.use();
    device.gl.uniform1i(p.uniform('uShadowMap'), 1);
  }
}

/**
 * The shared lit program, with per-pass uniforms uploaded once per pass. Two variants: one
 * that never discards (so the rasterizer keeps its early depth and stencil tests) for every
 * pass without a discard plane, and one compiled on first use for clipping="discard" passes.
 */
export class LitProgram {
  private readonly plain: LitVariant;
  private clipping: LitVariant | null = null;
  private current: LitVariant;
  private shadowTexel = 1 / DEFAULT_SHADOW_MAP_SIZE;
  private readonly lightColor = new Float32Array([1.6, 1.6, 1.6]);
  private readonly skyColor = new Float32Array([0.4, 0.4, 0.44]);
  private readonly groundColor = new Float32Array([0.08, 0.08, 0.08]);

  constructor(private readonly device: GLDevice) {
    this.plain = new LitVariant(device, new Program(device, 'lit', LIT_VERTEX, LIT_FRAGMENT));
    this.current = this.plain;
  }

  /** Binds the program and, once per pass, the pass's matrices, camera and light. */
  bindPass(context: DrawContext): void {
    const gl = this.device.gl;
    const plane = context.clipPlane;
    const v = keepsAll(plane)
      ? this.plain
      : (this.clipping ??= new LitVariant(this.device, new Program(this.device, 'lit (discard)', LIT_VERTEX, LIT_FRAGMENT_DISCARD)));
    this.current = v;
    const p = v.program;
    p.use();
    // Renderers of several elements share this program: a pass is theirs and its serial.
    if (v.uploadedPass === context.passSerial && v.uploadedContext === context) return;
    v.uploadedPass = context.passSerial;
    v.uploadedContext = context;
    gl.uniformMatrix4fv(p.uniform('uReflection'), false, context.reflection);
    gl.uniformMatrix4fv(p.uniform('uViewProjection'), false, context.viewProjection);
    gl.uniformMatrix4fv(p.uniform('uShadowMatrix'), false, context.shadowMatrix);
    gl.uniform3fv(p.uniform('uCameraPosition'), context.cameraPosition);
    gl.uniform3fv(p.uniform('uLightDirection'), context.lightDirection);
    gl.uniform3fv(p.uniform('uUp'), context.up);
    gl.uniform3fv(p.uniform('uLightColor'), this.lightColor);
    gl.uniform3fv(p.uniform('uSkyColor'), this.skyColor);
    gl.uniform3fv(p.uniform('uGroundColor'), this.groundColor);
    gl.uniform1f(p.uniform('uShadows'), context.shadows && context.shadowMap ? 1 : 0);
    gl.uniform1f(p.uniform('uShadowTexel'), this.shadowTexel);
    this.device.state.bindTexture(1, gl.TEXTURE_2D, context.shadowMap);
  }

  /** Takes the light rig's colours; re-uploads them on the next pass only when they changed. */
  setLighting(lighting: LightingSettings): void {
    const h = lighting.hemisphereIntensity;
    const d = lighting.directionalIntensity;
    if (
      setChanged(this.skyColor, lighting.sky[0] * h, lighting.sky[1] * h, lighting.sky[2] * h) |
      setChanged(this.groundColor, lighting.ground[0] * h, lighting.ground[1] * h, lighting.ground[2] * h) |
      setChanged(this.lightColor, d, d, d)
    ) {
      this.invalidate();
    }
  }

  /** Makes the next {@link bindPass} of each variant upload its per-pass uniforms. */
  private invalidate(): void {
    this.plain.uploadedPass = -1;
    if (this.clipping) this.clipping.uploadedPass = -1;
  }

  /** Sets the shadow map's texel size (after a resize of the map). */
  setShadowMapSize(size: number): void {
    if (this.shadowTexel === 1 / size) return;
    this.shadowTexel = 1 / size;
    this.invalidate();
  }

  /** Sets one draw's model matrix and material; call after {@link bindPass}. */
  setDraw(model: ReadonlyMat4, material: LitMaterial, clipPlane: ReadonlyVec4): void {
    const gl = this.device.gl;
    const v = this.current;
    gl.uniformMatrix4fv(v.model, false, model);
    mat3.normalFromMat4(normalMatrix, model);
    gl.uniformMatrix3fv(v.normal, false, normalMatrix);
    const c = material.color;
    gl.uniform4f(v.color, c[0], c[1], c[2], material.opacity);
    gl.uniform3fv(v.specular, material.specular);
    gl.uniform1f(v.shininess, material.shininess);
    gl.uniform1f(v.fresnel, material.fresnel ? 1 : 0);
    // The plain variant has no discard plane (its location is null).
    if (v !== this.plain) gl.uniform4fv(v.clipPlane, material.clipped ? clipPlane : KEEP_ALL_PLANE);
  }

  dispose(): void {
    this.plain.program.dispose();
    this.clipping?.program.dispose();
    this.clipping = null;
  }
}

/** Writes (x, y, z) into `out`; 1 when a value changed (as float32), else 0. */
function setChanged(out: Float32Array, x: number, y: number, z: number): number {
  if (out[0] === Math.fround(x) && out[1] === Math.fround(y) && out[2] === Math.fround(z)) return 0;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return 1;
}
