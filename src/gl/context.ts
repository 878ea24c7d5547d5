import { WebGLUnavailableError } from './webgl-unavailable-error.js';

/** Context attributes planar-mirror needs: the stencil buffer is what masks each mirror. */
export const CONTEXT_ATTRIBUTES: WebGLContextAttributes = Object.freeze({
  alpha: true,
  premultipliedAlpha: true,
  antialias: true,
  depth: true,
  stencil: true,
  preserveDrawingBuffer: false,
  powerPreference: 'high-performance',
});

/**
 * Creates the WebGL2 context of a canvas and checks that it has the 8 stencil bits that mirror
 * masking and recursion counting need. Throws {@link WebGLUnavailableError} otherwise.
 */
export function createWebGL2Context(
  canvas: HTMLCanvasElement | OffscreenCanvas,
  overrides: WebGLContextAttributes = {},
): WebGL2RenderingContext {
  let gl: WebGL2RenderingContext | null = null;
  try {
    gl = canvas.getContext('webgl2', { ...CONTEXT_ATTRIBUTES, ...overrides }) as WebGL2RenderingContext | null;
  } catch (error) {
    throw new WebGLUnavailableError(`WebGL2 could not be created: ${String(error)}`);
  }
  if (!gl) throw new WebGLUnavailableError('WebGL2 is not available in this browser or on this device.');
  const stencilBits = gl.getParameter(gl.STENCIL_BITS) as number;
  if (stencilBits < 8) {
    throw new WebGLUnavailableError(`WebGL2 context has ${stencilBits} stencil bits; planar-mirror needs 8.`);
  }
  return gl;
}
