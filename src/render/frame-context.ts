import { mat4, vec3, type ReadonlyMat4, type ReadonlyVec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import type { MeshData } from '../geometry/mesh-data.js';
import type { GLDevice } from '../gl/gl-device.js';
import { KEEP_ALL_PLANE } from '../math/plane.js';
import { DepthProgram } from '../programs/depth-program.js';
import { LitProgram, type LitPass } from '../programs/lit-program.js';
import type { DrawContext, PassKind } from '../scene/draw-context.js';
import type { MeshMaterial } from '../scene/material.js';
import type { SceneObject } from '../scene/scene-object.js';
import type { GpuUses } from './gpu-uses.js';

/** The renderer's one mutable {@link DrawContext}, re-pointed at each pass (no per-frame objects). */
export class FrameContext implements DrawContext, LitPass {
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
  /** The object being drawn (whose meshes {@link drawMesh} records), null between draws. */
  object: SceneObject | null = null;
  readonly gl: WebGL2RenderingContext;
  private readonly lit: LitProgram;
  private readonly depthProgram: DepthProgram;

  constructor(
    device: GLDevice,
    private readonly uses: GpuUses,
  ) {
    this.gl = device.gl;
    this.lit = device.cache.shared(LitProgram);
    this.depthProgram = device.cache.shared(DepthProgram);
  }

  beginPass(pass: PassKind, depth: number, viewProjection: ReadonlyMat4, reflection: ReadonlyMat4): void {
    this.pass = pass;
    this.depth = depth;
    this.viewProjection = viewProjection;
    this.reflection = reflection;
    this.clipPlane = KEEP_ALL_PLANE;
    this.pixelRadius = Infinity;
    this.passSerial++;
  }

  drawMesh(data: MeshData, model: ReadonlyMat4, material: MeshMaterial): void {
    const object = this.object;
    if (object === null) throw new PlanarMirrorError('drawMesh() draws only from inside a SceneObject\'s draw()');
    const mesh = this.uses.mesh(object, data);
    if (this.pass === 'shadow') {
      this.depthProgram.bind(this.viewProjection);
      this.depthProgram.setModel(model);
    } else {
      const map = material.map && mesh.hasUvs ? this.uses.texture(object, material.map) : null;
      this.lit.bindPass(this, material.alphaMode === 'mask');
      this.lit.setDraw(model, material, null, map, mesh.hasColors);
    }
    mesh.draw();
  }
}
