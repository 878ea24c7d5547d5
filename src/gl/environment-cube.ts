import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';
import { Program } from './program.js';
import { renderState } from './render-state.js';
import { BRIGHTEST_TEXEL, environmentTexels } from '../math/environment-texels.js';
import { EQUIRECT_FRAGMENT, FULLSCREEN_VERTEX, INTEGRATE_FRAGMENT, PREFILTER_FRAGMENT, STUDIO_FRAGMENT } from '../shaders/environment-shaders.js';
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
/** The set-up passes' state: full-screen triangles, no depth, no culling, no blending. */
const ENVIRONMENT_PASS = renderState({ depthTest: false, depthWrite: false, cullBackFaces: false });
/** The unit the equirectangular image is read from while the source cube is drawn. */
const IMAGE_UNIT = 1;

/**
 * One environment's prefiltered light: the built-in neutral studio (image null) or an
 * equirectangular image, drawn into a source cube and prefiltered on the GPU into a cube whose
 * mip k is the GGX lobe of roughness 1 − √(1 − k / maxLod) (as three.js's PMREM does). A
 * counted entry of the device's GPU cache, keyed by the image (or {@link STUDIO_KEY}): elements
 * with the same image share one, prefiltered once; each element's own image is its own. About
 * 3.7 M texture reads to make (about 210 ms on a 2-core software rasterizer). Float (RGBA16F)
 * where EXT_color_buffer_float allows, so the studio's panels keep their brightness; else RGBA8
 * (values clamped at 1: highlights dimmer, nothing else changes).
 */
export class EnvironmentCube implements GpuResource {
  /** The prefiltered cube. */
  readonly texture: WebGLTexture;
  readonly maxLod = ENVIRONMENT_LEVELS - 1;
  /**
   * What the light read from the cube is multiplied by: 1, or more for an image brighter than a
   * half float holds, which was scaled down to fit (the programs fold it into the intensity).
   */
  radianceScale = 1;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    image: EnvironmentImage | null,
    private readonly highDynamicRange: boolean,
  ) {
    this.texture = this.createCube(ENVIRONMENT_SIZE, ENVIRONMENT_LEVELS);
    this.build(image);
  }

  /** Deletes the cube; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.device.state.forget(this.texture);
    this.device.gl.deleteTexture(this.texture);
    this.device.resources.release();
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
        this.drawFaces(program, this.texture, ENVIRONMENT_SIZE >> level, level, () => {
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

}

/** The key of the built-in studio's cube in the GPU cache (an image is its own key). */
export const STUDIO_KEY: object = Object.freeze({ environment: 'studio' });
