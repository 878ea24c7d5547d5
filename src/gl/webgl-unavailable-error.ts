import { PlanarMirrorError } from '../errors.js';

/** Thrown when a canvas cannot give a WebGL2 context with an 8-bit stencil buffer. */
export class WebGLUnavailableError extends PlanarMirrorError {
  readonly type = 'webgl-unavailable';
  constructor(message: string) {
    super(message);
    this.name = 'WebGLUnavailableError';
  }
}
