import { BRDF_TABLE_UNIT, EnvironmentMaps } from '../gl/environment-maps.js';
import { COPY_TABLE_UNIT } from '../gl/copy-texture.js';
import type { GLDevice } from '../gl/gl-device.js';
import type { Program } from '../gl/program.js';
import { DeformUniforms } from './deform-uniforms.js';
import type { LitPass } from './lit-program.js';
import { PhysicalUniforms } from './physical-uniforms.js';
import { extensionCode, type PunctualUploader } from '../extension-code.js';

/** The texture unit of a draw's first material map ({@link MATERIAL_MAPS} order from there). */
export const FIRST_MAP_UNIT = 4;
/** The material maps' samplers, in MATERIAL_MAPS order (a variant without extensions has the first five). */
const MAP_SAMPLERS = [
  'uBaseColorMap', 'uMetalnessRoughnessMap', 'uNormalMap', 'uOcclusionMap', 'uEmissiveMap',
  'uClearcoatMap', 'uClearcoatRoughnessMap', 'uClearcoatNormalMap', 'uSheenColorMap', 'uSheenRoughnessMap',
  'uSpecularMap', 'uSpecularColorMap', 'uTransmissionMap', 'uThicknessMap',
];

/** One compiled variant of the lit program (lit-program.ts), with its uniform locations. */
export class LitVariant {
  uploadedPass = -1;
  uploadedFrom: LitPass | null = null;
  readonly model: WebGLUniformLocation | null;
  readonly normal: WebGLUniformLocation | null;
  readonly color: WebGLUniformLocation | null;
  readonly metalness: WebGLUniformLocation | null;
  readonly roughness: WebGLUniformLocation | null;
  readonly emissive: WebGLUniformLocation | null;
  readonly fresnel: WebGLUniformLocation | null;
  readonly mirrorSurface: WebGLUniformLocation | null;
  readonly maps: WebGLUniformLocation | null;
  readonly uvSets: WebGLUniformLocation | null;
  readonly uvTransforms: (WebGLUniformLocation | null)[];
  readonly normalScale: WebGLUniformLocation | null;
  readonly occlusionStrength: WebGLUniformLocation | null;
  readonly unlit: WebGLUniformLocation | null;
  readonly hasVertexColors: WebGLUniformLocation | null;
  readonly alphaMode: WebGLUniformLocation | null;
  readonly alphaCutoff: WebGLUniformLocation | null;
  readonly clipPlane: WebGLUniformLocation | null;
  readonly reflection: WebGLUniformLocation | null;
  readonly viewProjection: WebGLUniformLocation | null;
  readonly shadowMatrix: WebGLUniformLocation | null;
  readonly cameraPosition: WebGLUniformLocation | null;
  readonly lightDirection: WebGLUniformLocation | null;
  readonly sunRadiance: WebGLUniformLocation | null;
  readonly shadowIntensity: WebGLUniformLocation | null;
  readonly environmentIntensity: WebGLUniformLocation | null;
  readonly exposure: WebGLUniformLocation | null;
  readonly toneMapping: WebGLUniformLocation | null;
  readonly environmentFrame: WebGLUniformLocation | null;
  readonly shadows: WebGLUniformLocation | null;
  readonly shadowTexel: WebGLUniformLocation | null;
  /** The skinning and morphing uniforms of a deform variant; null for the others. */
  readonly deform: DeformUniforms | null;
  /** The material extensions' uniforms of a variant with any (physical-features.ts); null for the others. */
  readonly physical: PhysicalUniforms | null;
  /** The punctual lights' uniforms of a variant compiled with them; null for the others. */
  readonly punctual: PunctualUploader | null;
  /**
   * What the per-draw scalar and vector uniforms hold now (a uniform is the program's state, and
   * only this variant sets its material uniforms): a draw uploads only what differs from the
   * draw before, so a thousand boxes that differ in colour cost a call each for their colour.
   */
  private readonly held = new Map<WebGLUniformLocation, number>();
  private readonly heldVectors = new Map<WebGLUniformLocation, Float32Array>();
  /** The model matrix uModel holds (NaN: none yet): a static batch draws every piece with the identity. */
  private readonly heldModel = new Float32Array(16).fill(NaN);
  private readonly gl: WebGL2RenderingContext;

  constructor(
    device: GLDevice,
    readonly program: Program,
    deforms: boolean,
    punctual = false,
    features = 0,
  ) {
    const p = program;
    this.gl = device.gl;
    this.deform = deforms ? new DeformUniforms(device, p) : null;
    this.physical = features !== 0 ? new PhysicalUniforms(device, p, features) : null;
    this.punctual = punctual ? extensionCode.punctual!.uniforms(p) : null;
    this.model = p.uniform('uModel');
    this.normal = p.uniform('uNormalMatrix');
    this.color = p.uniform('uColor');
    this.metalness = p.uniform('uMetalness');
    this.roughness = p.uniform('uRoughness');
    this.emissive = p.uniform('uEmissive');
    this.fresnel = p.uniform('uFresnel');
    this.mirrorSurface = p.uniform('uMirrorSurface');
    this.maps = p.uniform('uMaps');
    this.uvSets = p.uniform('uUvSets');
    this.uvTransforms = MAP_SAMPLERS.map((_, i) => p.uniform(`uUvTransforms[${i}]`));
    this.normalScale = p.uniform('uNormalScale');
    this.occlusionStrength = p.uniform('uOcclusionStrength');
    this.unlit = p.uniform('uUnlit');
    this.hasVertexColors = p.uniform('uHasVertexColors');
    this.alphaMode = p.uniform('uAlphaMode');
    this.alphaCutoff = p.uniform('uAlphaCutoff');
    this.clipPlane = p.uniform('uClipPlane');
    this.reflection = p.uniform('uReflection');
    this.viewProjection = p.uniform('uViewProjection');
    this.shadowMatrix = p.uniform('uShadowMatrix');
    this.cameraPosition = p.uniform('uCameraPosition');
    this.lightDirection = p.uniform('uLightDirection');
    this.sunRadiance = p.uniform('uSunRadiance');
    this.shadowIntensity = p.uniform('uShadowIntensity');
    this.environmentIntensity = p.uniform('uEnvironmentIntensity');
    this.exposure = p.uniform('uExposure');
    this.toneMapping = p.uniform('uToneMapping');
    this.environmentFrame = p.uniform('uEnvironmentFrame');
    this.shadows = p.uniform('uShadows');
    this.shadowTexel = p.uniform('uShadowTexel');
    device.cache.shared(EnvironmentMaps).setUp(p);
    const gl = device.gl;
    gl.uniform1i(p.uniform('uShadowMap'), 1);
    gl.uniform1i(p.uniform('uBRDFTable'), BRDF_TABLE_UNIT);
    gl.uniform1i(p.uniform('uCopies'), COPY_TABLE_UNIT);
    for (let i = 0; i < MAP_SAMPLERS.length; i++) gl.uniform1i(p.uniform(MAP_SAMPLERS[i]), FIRST_MAP_UNIT + i);
  }

  /**
   * Whether `model` differs from the model matrix uModel holds; if so, takes it as held (the
   * caller uploads it). Compared as given: a matrix of doubles that rounds to the held floats
   * counts as changed, which costs an upload, never a wrong draw.
   */
  modelChanged(model: ArrayLike<number>): boolean {
    const held = this.heldModel;
    let changed = false;
    for (let i = 0; i < 16; i++) {
      if (held[i] !== model[i]) {
        changed = true;
        held[i] = model[i];
      }
    }
    return changed;
  }

  /** Sets a float uniform of this variant (bound) unless it holds `x` already. */
  float(location: WebGLUniformLocation | null, x: number): void {
    if (location === null || this.held.get(location) === x) return;
    this.held.set(location, x);
    this.gl.uniform1f(location, x);
  }

  /** Sets an int uniform of this variant (bound) unless it holds `x` already. */
  int(location: WebGLUniformLocation | null, x: number): void {
    if (location === null || this.held.get(location) === x) return;
    this.held.set(location, x);
    this.gl.uniform1i(location, x);
  }

  /** Sets a vec3 or vec4 uniform (`w` undefined: vec3) of this variant (bound) unless it holds the value already. */
  vector(location: WebGLUniformLocation | null, x: number, y: number, z: number, w?: number): void {
    if (location === null) return;
    let held = this.heldVectors.get(location);
    const four = w !== undefined;
    if (held && held[0] === Math.fround(x) && held[1] === Math.fround(y) && held[2] === Math.fround(z) && (!four || held[3] === Math.fround(w))) return;
    if (!held) this.heldVectors.set(location, (held = new Float32Array(4)));
    held[0] = x;
    held[1] = y;
    held[2] = z;
    if (four) {
      held[3] = w;
      this.gl.uniform4f(location, x, y, z, w);
    } else {
      this.gl.uniform3f(location, x, y, z);
    }
  }
}
