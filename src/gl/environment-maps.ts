import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';
import { Program } from './program.js';
import { environmentBRDFTable } from '../math/brdf.js';
import { sheenAlbedoTable } from '../math/physical-brdf.js';

/** The midpoint rule's steps per angle of the sheen's albedo (within 4% of 128 steps at grazing views, 1% elsewhere). */
const SHEEN_ALBEDO_STEPS = 16;
import { renderState } from './render-state.js';
import { BRIGHTEST_TEXEL, environmentTexels } from '../math/environment-texels.js';
import { EQUIRECT_FRAGMENT, FULLSCREEN_VERTEX, INTEGRATE_FRAGMENT, PREFILTER_FRAGMENT, STUDIO_FRAGMENT } from '../shaders/environment-shaders.js';
import { PlanarMirrorError } from '../errors.js';
import type { EnvironmentImage } from '../loaders/load-environment.js';

/** Face size of the cube the studio is drawn into before prefiltering (mips down to 1). */
export const ENVIRONMENT_SOURCE_SIZE = 128;
/** Face size of the prefiltered cube's sharpest level. */
export const ENVIRONMENT_SIZE = 128;
/**
 * Prefiltered levels: 128² (roughness 0) down to 8² (roughness 1); level k holds roughness
 * 1 − √(1 − k / 4) (0, 0.13, 0.29, 0.5, 1), as three.js's PMREM and Filament, whose shaders read
 * roughness r at level 4 r (2 − r): more levels where a lobe changes fastest.
 */
export const ENVIRONMENT_LEVELS = 5;
/**
 * How each level is made: GGX samples (filtered importance sampling) for the sharper ones, or
 * every texel of the source's small mip of `texels` a side weighed by the lobe (no samples: no
 * fireflies or bands from a sun) for the rough ones: 16² (5.6° texels) for roughness 0.5, whose
 * lobe is 36° wide, and 32² for roughness 1, the cosine lobe that the diffuse light reads, where a
 * sun's direction matters most (from 16², a face at 63° from the sun was lit 16% too little).
 */
const LEVEL_FILTERS: readonly ({ samples: number } | { texels: number })[] = [
  { samples: 1 }, { samples: 32 }, { samples: 64 }, { texels: 16 }, { texels: 32 },
];
/** An image is averaged down to this width before upload: two pixels a source texel at the equator. */
const IMAGE_MAX_WIDTH = 8 * ENVIRONMENT_SOURCE_SIZE;
/** The split sum's table: 32 x 32 (n·v, roughness) pairs of 128 samples. */
export const BRDF_TABLE_SIZE = 32;
/** Samples per (n·v, roughness) pair of the table. */
export const BRDF_TABLE_SAMPLES = 128;

/** The set-up passes' state: full-screen triangles, no depth, no culling, no blending. */
const ENVIRONMENT_PASS = renderState({ depthTest: false, depthWrite: false, cullBackFaces: false });

/** The texture units the lit and panel programs read the image-based light from. */
export const ENVIRONMENT_UNIT = 2;
export const BRDF_TABLE_UNIT = 3;
/** The unit the equirectangular image is read from while the source cube is drawn. */
const IMAGE_UNIT = 1;

/**
 * The image-based light of a context (one, from its GPU cache): the built-in neutral studio or
 * an equirectangular image ({@link setImage}, from `Renderer.environment`; shared by every
 * renderer on the context, so the last image set wins), prefiltered on the GPU into a cube whose mip k is the GGX lobe of roughness 1 − √(1 − k / maxLod) (as
 * three.js's PMREM does), and the split sum's BRDF table. Made once per context, in about
 * 3.7 M texture reads (about 210 ms on a 2-core software rasterizer, 110 ms before #31); rebuilt with the
 * context after a loss. Float (RGBA16F) targets where
 * EXT_color_buffer_float allows, so the studio's panels keep their brightness; else RGBA8
 * (values clamped at 1: highlights dimmer, nothing else changes).
 */
export class EnvironmentMaps implements GpuResource {
  /** The prefiltered cube. */
  readonly environment: WebGLTexture;
  readonly brdfTable: WebGLTexture;
  readonly maxLod = ENVIRONMENT_LEVELS - 1;
  /** Whether the cubes hold half floats (false: 8-bit, clamped). */
  readonly highDynamicRange: boolean;
  /**
   * What the light read from the cube is multiplied by: 1, or more for an image brighter than a
   * half float holds, which was scaled down to fit (the programs fold it into the intensity).
   */
  radianceScale = 1;
  private disposed = false;
  /** The table's (scale, bias) and sheen albedo per texel, RGBA (the sheen's B filled on first need). */
  private brdfTexels: Float32Array | null = null;
  private sheenFilled = false;

  constructor(private readonly device: GLDevice) {
    const gl = device.gl;
    this.highDynamicRange = gl.getExtension('EXT_color_buffer_float') !== null;
    this.brdfTable = this.createBRDFTable();
    this.environment = this.createCube(ENVIRONMENT_SIZE, ENVIRONMENT_LEVELS);
    this.build(null);
  }

  /**
   * Makes `image` (an equirectangular panorama, linear RGB) the light, or the built-in studio
   * again for null: the prefiltered cube is redrawn in place (the same texture, so programs that
   * hold it need not know), through a source cube and the image's texture that live only while
   * it is drawn. About the cost of the first build plus the image's upload.
   *
   * @throws PlanarMirrorError when the image is larger than the GPU's largest texture (nothing changes)
   */
  setImage(image: EnvironmentImage | null): void {
    this.check(image);
    this.build(image);
  }

  /**
   * Throws unless {@link setImage} can take `image` (null, the studio, it always can): a
   * renderer checks an image when it is given one, and uploads it later, before its next frame.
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

  /** Draws the source cube (studio or image), its mips, then the prefiltered levels from it. */
  private build(image: EnvironmentImage | null): void {
    const device = this.device;
    const gl = device.gl;
    const framebuffer = device.resources.track(gl.createFramebuffer(), 'the environment framebuffer');
    const source = this.createCube(ENVIRONMENT_SOURCE_SIZE, Math.log2(ENVIRONMENT_SOURCE_SIZE) + 1);
    const picture = image ? this.createImageTexture(image) : null;
    this.radianceScale = picture ? 1 / picture.scale : 1;
    const draw = picture
      ? new Program(device, 'equirectangular environment', FULLSCREEN_VERTEX, EQUIRECT_FRAGMENT)
      : new Program(device, 'studio environment', FULLSCREEN_VERTEX, STUDIO_FRAGMENT);
    const prefilter = new Program(device, 'environment prefilter', FULLSCREEN_VERTEX, PREFILTER_FRAGMENT);
    const integrate = new Program(device, 'environment integration', FULLSCREEN_VERTEX, INTEGRATE_FRAGMENT);
    try {
      const state = device.state;
      state.bindFramebuffer(framebuffer);
      state.disableScissor();
      state.apply(ENVIRONMENT_PASS);
      state.bindVertexArray(null);
      this.drawFaces(draw, source, ENVIRONMENT_SOURCE_SIZE, 0, () => {
        if (!picture) return;
        gl.uniform1i(draw.uniform('uImage'), IMAGE_UNIT);
        gl.uniform1f(draw.uniform('uImageHeight'), picture.height);
      });
      // generateMipmap acts on the active unit: unbinding first makes the cache select unit 0
      // (it skips a bind it has made already, so the image's upload on unit 1 or the frame
      // before a rebuild would leave another unit active).
      state.bindTexture(0, gl.TEXTURE_CUBE_MAP, null);
      state.bindTexture(0, gl.TEXTURE_CUBE_MAP, source);
      gl.generateMipmap(gl.TEXTURE_CUBE_MAP);
      for (let level = 0; level < ENVIRONMENT_LEVELS; level++) {
        const roughness = 1 - Math.sqrt(1 - level / this.maxLod);
        const filter = LEVEL_FILTERS[level];
        const program = 'texels' in filter ? integrate : prefilter;
        this.drawFaces(program, this.environment, ENVIRONMENT_SIZE >> level, level, () => {
          gl.uniform1i(program.uniform('uSource'), 0);
          gl.uniform1f(program.uniform('uRoughness'), roughness);
          if ('texels' in filter) {
            gl.uniform1f(program.uniform('uSourceLod'), Math.log2(ENVIRONMENT_SOURCE_SIZE / filter.texels));
            gl.uniform1i(program.uniform('uSourceTexels'), filter.texels);
          } else {
            gl.uniform1f(program.uniform('uSourceSize'), ENVIRONMENT_SOURCE_SIZE);
            gl.uniform1i(program.uniform('uSamples'), filter.samples);
          }
        });
      }
      state.bindFramebuffer(null);
    } finally {
      draw.dispose();
      prefilter.dispose();
      integrate.dispose();
      device.state.forget(framebuffer);
      gl.deleteFramebuffer(framebuffer);
      device.resources.release();
      for (const texture of picture ? [source, picture.texture] : [source]) {
        device.state.forget(texture);
        gl.deleteTexture(texture);
        device.resources.release();
      }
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

  /** Binds the cube and the table to their units (through the state cache: cheap when bound). */
  bind(): void {
    const gl = this.device.gl;
    this.device.state.bindTexture(ENVIRONMENT_UNIT, gl.TEXTURE_CUBE_MAP, this.environment);
    this.device.state.bindTexture(BRDF_TABLE_UNIT, gl.TEXTURE_2D, this.brdfTable);
  }

  /** Deletes both textures; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    for (const texture of [this.environment, this.brdfTable]) {
      this.device.state.forget(texture);
      gl.deleteTexture(texture);
      this.device.resources.release();
    }
  }

  /** Draws `program` into the six faces of `cube` at `level` (`size` texels a side). */
  private drawFaces(program: Program, cube: WebGLTexture, size: number, level: number, setUniforms: () => void): void {
    const gl = this.device.gl;
    program.use();
    setUniforms();
    gl.uniform1f(program.uniform('uFaceSize'), size);
    this.device.state.setViewport(0, 0, size, size);
    for (let face = 0; face < 6; face++) {
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, cube, level);
      gl.uniform1i(program.uniform('uFace'), face);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }
  }

  private createCube(size: number, levels: number): WebGLTexture {
    const gl = this.device.gl;
    const texture = this.device.resources.track(gl.createTexture(), 'an environment cube map');
    this.device.state.bindTexture(0, gl.TEXTURE_CUBE_MAP, texture);
    gl.texStorage2D(gl.TEXTURE_CUBE_MAP, levels, this.highDynamicRange ? gl.RGBA16F : gl.RGBA8, size, size);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return texture;
  }

  /**
   * The panorama as a half-float texture, wrapping round in u: averaged down to at most
   * {@link IMAGE_MAX_WIDTH} and scaled to what a half float holds (environmentTexels), then
   * mipmapped where half floats can be rendered to (the source cube's taps read the level that
   * matches its texels). RGBA, since RGB16F cannot be rendered to, so not mipmapped.
   */
  private createImageTexture(image: EnvironmentImage): { texture: WebGLTexture; height: number; scale: number } {
    const gl = this.device.gl;
    // 8-bit cubes clamp at 1 anyway: scaled down, their light would only lose precision.
    const texels = environmentTexels(image.width, image.height, image.data, IMAGE_MAX_WIDTH, this.highDynamicRange ? BRIGHTEST_TEXEL : Infinity);
    const texture = this.device.resources.track(gl.createTexture(), 'the environment image');
    this.device.state.bindTexture(IMAGE_UNIT, gl.TEXTURE_2D, texture);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, texels.width, texels.height, 0, gl.RGBA, gl.FLOAT, texels.data);
    if (this.highDynamicRange) gl.generateMipmap(gl.TEXTURE_2D);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, this.highDynamicRange ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return { texture, height: texels.height, scale: texels.scale };
  }

  /**
   * Fills the BRDF table's B channel with the white sheen's directional albedo
   * (KHR_materials_sheen), once, when a sheen material is first drawn: about 0.1 s of CPU on
   * this project's 2-core machine, which a scene without sheen never pays.
   */
  ensureSheenAlbedo(): void {
    const texels = this.brdfTexels;
    if (this.sheenFilled || texels === null) return;
    this.sheenFilled = true;
    const sheen = sheenAlbedoTable(BRDF_TABLE_SIZE, SHEEN_ALBEDO_STEPS);
    for (let i = 0; i < sheen.length; i++) texels[4 * i + 2] = Math.min(sheen[i], 1);
    const gl = this.device.gl;
    this.device.state.bindTexture(BRDF_TABLE_UNIT, gl.TEXTURE_2D, this.brdfTable);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, BRDF_TABLE_SIZE, BRDF_TABLE_SIZE, 0, gl.RGBA, gl.FLOAT, texels);
  }

  private createBRDFTable(): WebGLTexture {
    const gl = this.device.gl;
    const texture = this.device.resources.track(gl.createTexture(), 'the environment BRDF table');
    this.device.state.bindTexture(0, gl.TEXTURE_2D, texture);
    const table = environmentBRDFTable(BRDF_TABLE_SIZE, BRDF_TABLE_SAMPLES);
    // RGBA: B is the sheen's albedo (ensureSheenAlbedo), A unused.
    const texels = new Float32Array(BRDF_TABLE_SIZE * BRDF_TABLE_SIZE * 4);
    for (let i = 0; i < BRDF_TABLE_SIZE * BRDF_TABLE_SIZE; i++) {
      texels[4 * i] = table[2 * i];
      texels[4 * i + 1] = table[2 * i + 1];
    }
    this.brdfTexels = texels;
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, BRDF_TABLE_SIZE, BRDF_TABLE_SIZE, 0, gl.RGBA, gl.FLOAT, texels);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return texture;
  }
}
