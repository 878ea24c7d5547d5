import { mat4, vec3, type ReadonlyMat4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import type { Program } from '../gl/program.js';
import type { MeshMaterial } from '../scene/material.js';
import { SCENE_COPY_UNIT } from '../gl/scene-copy.js';
import { CLEARCOAT, SHEEN, SPECULAR, TRANSMISSION } from './physical-features.js';

const scale = vec3.create();
const WHITE = [1, 1, 1] as const;
const BLACK = [0, 0, 0] as const;

/**
 * The uniforms of the glTF material extensions in one lit variant (locations of the features it
 * was compiled with, null for the rest, which GL ignores), and their upload per draw.
 */
export class PhysicalUniforms {
  private readonly clearcoat: WebGLUniformLocation | null;
  private readonly clearcoatRoughness: WebGLUniformLocation | null;
  private readonly clearcoatNormalScale: WebGLUniformLocation | null;
  private readonly sheenColor: WebGLUniformLocation | null;
  private readonly sheenRoughness: WebGLUniformLocation | null;
  private readonly ior: WebGLUniformLocation | null;
  private readonly specular: WebGLUniformLocation | null;
  private readonly specularColor: WebGLUniformLocation | null;
  private readonly transmission: WebGLUniformLocation | null;
  private readonly thickness: WebGLUniformLocation | null;
  private readonly attenuationDistance: WebGLUniformLocation | null;
  private readonly attenuationColor: WebGLUniformLocation | null;
  private readonly modelScale: WebGLUniformLocation | null;

  constructor(
    private readonly device: GLDevice,
    p: Program,
    private readonly features: number,
  ) {
    this.clearcoat = p.uniform('uClearcoat');
    this.clearcoatRoughness = p.uniform('uClearcoatRoughness');
    this.clearcoatNormalScale = p.uniform('uClearcoatNormalScale');
    this.sheenColor = p.uniform('uSheenColor');
    this.sheenRoughness = p.uniform('uSheenRoughness');
    this.ior = p.uniform('uIor');
    this.specular = p.uniform('uSpecular');
    this.specularColor = p.uniform('uSpecularColor');
    this.transmission = p.uniform('uTransmission');
    this.thickness = p.uniform('uThickness');
    this.attenuationDistance = p.uniform('uAttenuationDistance');
    this.attenuationColor = p.uniform('uAttenuationColor');
    this.modelScale = p.uniform('uModelScale');
    p.use();
    device.gl.uniform1i(p.uniform('uSceneCopy'), SCENE_COPY_UNIT);
  }

  /** Uploads `material`'s extension values (after LitProgram.setDraw's own). */
  set(material: MeshMaterial, model: ReadonlyMat4): void {
    const gl = this.device.gl;
    const f = this.features;
    if (f & CLEARCOAT) {
      gl.uniform1f(this.clearcoat, material.clearcoat ?? 0);
      gl.uniform1f(this.clearcoatRoughness, material.clearcoatRoughness ?? 0);
      gl.uniform1f(this.clearcoatNormalScale, material.clearcoatNormalScale ?? 1);
    }
    if (f & SHEEN) {
      gl.uniform3fv(this.sheenColor, material.sheenColor ?? BLACK);
      gl.uniform1f(this.sheenRoughness, material.sheenRoughness ?? 0);
    }
    if (f & SPECULAR) {
      gl.uniform1f(this.ior, material.ior ?? 1.5);
      gl.uniform1f(this.specular, material.specular ?? 1);
      gl.uniform3fv(this.specularColor, material.specularColor ?? WHITE);
    }
    if (f & TRANSMISSION) {
      gl.uniform1f(this.transmission, material.transmission ?? 0);
      gl.uniform1f(this.thickness, material.thickness ?? 0);
      const distance = material.attenuationDistance ?? Infinity;
      gl.uniform1f(this.attenuationDistance, Number.isFinite(distance) ? distance : 0);
      gl.uniform3fv(this.attenuationColor, material.attenuationColor ?? WHITE);
      mat4.getScaling(scale, model);
      gl.uniform3fv(this.modelScale, scale);
    }
  }
}
