import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';
import type { Program } from './program.js';
import { sheenAlbedoTable } from '../math/physical-brdf.js';
import { PlanarMirrorError } from '../errors.js';
import type { EnvironmentImage } from '../loaders/load-environment.js';
import { ENVIRONMENT_LEVELS, EnvironmentCube, STUDIO_KEY } from './environment-cube.js';
import { BRDFTableSlices } from './brdf-table-slices.js';


/** The split sum's table: 32 x 32 (n·v, roughness) pairs of 128 samples. */
export const BRDF_TABLE_SIZE = 32;

/** The midpoint rule's steps per angle of the sheen's albedo (within 4% of 128 steps at grazing views, 1% elsewhere). */
const SHEEN_ALBEDO_STEPS = 16;
/** Samples per (n·v, roughness) pair of the table. */
export const BRDF_TABLE_SAMPLES = 128;

/** The texture units the lit and panel programs read the image-based light from. */
export const ENVIRONMENT_UNIT = 2;
export const BRDF_TABLE_UNIT = 3;

/**
 * The image-based light of a context (one, from its GPU cache): the split sum's BRDF table,
 * which every environment shares, and the environment cube selected now ({@link select}: each
 * renderer selects its own before it draws, so two elements on the page's one context each show
 * their own `environment-image`). The cubes are counted entries of the cache
 * ({@link acquire} / {@link release}), one per image, shared by the elements that use it.
 */
export class EnvironmentMaps implements GpuResource {
  readonly brdfTable: WebGLTexture;
  readonly maxLod = ENVIRONMENT_LEVELS - 1;
  /** Whether the cubes hold half floats (false: 8-bit, clamped). */
  readonly highDynamicRange: boolean;
  /** The cube the programs bind now (the studio's until a renderer selects another). */
  private current: EnvironmentCube | null = null;
  /** The cube the sky shows (skybox-image), or null: the light's. */
  private sky: EnvironmentCube | null = null;
  private disposed = false;
  /** The table's (scale, bias) and sheen albedo per texel, RGBA (the sheen's B filled on first need). */
  private brdfTexels: Float32Array | null = null;
  private sheenFilled = false;
  /** The table's rows, made a few a task until the first draw needs them all (brdf-table-slices.ts). */
  private readonly brdfSlices: BRDFTableSlices;

  constructor(private readonly device: GLDevice) {
    const gl = device.gl;
    this.highDynamicRange = gl.getExtension('EXT_color_buffer_float') !== null;
    this.brdfTable = this.createBRDFTable();
    this.brdfSlices = new BRDFTableSlices(BRDF_TABLE_SIZE, BRDF_TABLE_SAMPLES, (table) => this.uploadBRDFTable(table));
  }

  /**
   * The cube of `image` (null: the studio), made and prefiltered on first use; each call is one
   * more user that must {@link release} it.
   *
   * @throws PlanarMirrorError when the image is larger than the GPU's largest texture (nothing is made)
   */
  acquire(image: EnvironmentImage | null): EnvironmentCube {
    this.check(image);
    return this.device.cache.acquire(image ?? STUDIO_KEY, (device) => new EnvironmentCube(device, image, this.highDynamicRange));
  }

  /** One user fewer of `image`'s cube (the last frees it); `cube` is no longer selected (each renderer selects its own before it draws). */
  release(image: EnvironmentImage | null, cube: EnvironmentCube): void {
    if (this.current === cube) this.current = null;
    if (this.sky === cube) this.sky = null;
    this.device.cache.release(image ?? STUDIO_KEY);
  }

  /** Makes `cube` the one the programs bind, and `sky` (null: the same) the one the sky shows (a renderer, before it draws). */
  select(cube: EnvironmentCube, sky: EnvironmentCube | null = null): void {
    this.current = cube;
    this.sky = sky;
  }

  /** The radiance scale of the cube the sky shows. */
  get skyRadianceScale(): number {
    return (this.sky ?? this.current)?.radianceScale ?? 1;
  }

  /** Binds the sky's cube (skybox-image's, or the light's) and the table. */
  bindSky(): void {
    this.brdfSlices.finish();
    const gl = this.device.gl;
    this.device.state.bindTexture(ENVIRONMENT_UNIT, gl.TEXTURE_CUBE_MAP, (this.sky ?? this.current)?.texture ?? null);
    this.device.state.bindTexture(BRDF_TABLE_UNIT, gl.TEXTURE_2D, this.brdfTable);
  }

  /**
   * What the light read from the selected cube is multiplied by: 1, or more for an image brighter
   * than a half float holds (the programs fold it into the intensity).
   */
  get radianceScale(): number {
    return this.current?.radianceScale ?? 1;
  }

  /**
   * Throws unless a cube can be made of `image` (null, the studio, it always can): a renderer
   * checks an image when it is given one, and prefilters it later, before its next frame.
   *
   * @throws PlanarMirrorError when the image is larger than the GPU's largest texture
   */
  check(image: EnvironmentImage | null): void {
    if (!image) return;
    const gl = this.device.gl;
    const largest = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
    if (image.width > largest || image.height > largest) {
      throw new PlanarMirrorError(
        `the environment image is ${image.width} x ${image.height}, over this GPU's largest texture (${largest} pixels a side)`);
    }
  }

  /**
   * Points `program`'s `uEnvironment` sampler at the cube's unit and gives it `uEnvironmentMaxLod`
   * (once, at link time: every program that reads the environment does this the same way).
   */
  setUp(program: Program): void {
    const gl = this.device.gl;
    program.use();
    gl.uniform1i(program.uniform('uEnvironment'), ENVIRONMENT_UNIT);
    gl.uniform1f(program.uniform('uEnvironmentMaxLod'), this.maxLod);
  }

  /** Binds the selected cube and the table to their units (through the state cache: cheap when bound). */
  bind(): void {
    this.brdfSlices.finish();
    const gl = this.device.gl;
    this.device.state.bindTexture(ENVIRONMENT_UNIT, gl.TEXTURE_CUBE_MAP, this.current?.texture ?? null);
    this.device.state.bindTexture(BRDF_TABLE_UNIT, gl.TEXTURE_2D, this.brdfTable);
  }

  /** Deletes the table; safe to call twice (the cubes are the cache's). */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.current = null;
    this.brdfSlices.cancel();
    const gl = this.device.gl;
    this.device.state.forget(this.brdfTable);
    gl.deleteTexture(this.brdfTable);
    this.device.resources.release();
  }

  /**
   * Fills the BRDF table's B channel with the white sheen's directional albedo
   * (KHR_materials_sheen), once, when a sheen material is first drawn: about 0.1 s of CPU on
   * this project's 2-core machine, which a scene without sheen never pays.
   */
  ensureSheenAlbedo(): void {
    this.brdfSlices.finish();
    const texels = this.brdfTexels;
    if (this.sheenFilled || texels === null) return;
    this.sheenFilled = true;
    const sheen = sheenAlbedoTable(BRDF_TABLE_SIZE, SHEEN_ALBEDO_STEPS);
    for (let i = 0; i < sheen.length; i++) texels[4 * i + 2] = Math.min(sheen[i], 1);
    const gl = this.device.gl;
    this.device.state.bindTextureForUpload(gl.TEXTURE_2D, this.brdfTable, BRDF_TABLE_UNIT);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, BRDF_TABLE_SIZE, BRDF_TABLE_SIZE, 0, gl.RGBA, gl.FLOAT, texels);
  }

  /** The table's texture, empty until its rows are made (brdfSlices, then uploadBRDFTable). */
  private createBRDFTable(): WebGLTexture {
    const gl = this.device.gl;
    const texture = this.device.resources.track(gl.createTexture(), 'the environment BRDF table');
    this.device.state.bindTexture(0, gl.TEXTURE_2D, texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return texture;
  }

  /** Sends the finished (a, b) table; RGBA: B is the sheen's albedo (ensureSheenAlbedo), A unused. */
  private uploadBRDFTable(table: Float32Array): void {
    if (this.disposed) return;
    const gl = this.device.gl;
    const texels = new Float32Array(BRDF_TABLE_SIZE * BRDF_TABLE_SIZE * 4);
    for (let i = 0; i < BRDF_TABLE_SIZE * BRDF_TABLE_SIZE; i++) {
      texels[4 * i] = table[2 * i];
      texels[4 * i + 1] = table[2 * i + 1];
    }
    this.brdfTexels = texels;
    this.device.state.bindTextureForUpload(gl.TEXTURE_2D, this.brdfTable, BRDF_TABLE_UNIT);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, BRDF_TABLE_SIZE, BRDF_TABLE_SIZE, 0, gl.RGBA, gl.FLOAT, texels);
  }
}
