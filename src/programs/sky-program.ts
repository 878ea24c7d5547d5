import { mat3, mat4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { environmentFromRendered } from '../math/environment-frame.js';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import type { GroundProjection } from '../scene/ground-projection.js';
import type { LightingSettings } from '../scene/lighting.js';
import { SKY_FRAGMENT, SKY_VERTEX } from '../shaders/sky-shader.js';
import { TONE_MAPPING_INDEX } from '../math/tone-mapping.js';
import { ENVIRONMENT_UNIT, EnvironmentMaps } from '../gl/environment-maps.js';

const renderedFromClip = mat4.create();
const environmentFrame = mat3.create();
const worldFromRendered = mat4.create();
const environmentFromWorld = mat3.create();
const IDENTITY = mat4.create();

/** The environment as the background (background="environment", or skybox-image's own), one per device. */
export class SkyProgram {
  private readonly program: Program;
  private readonly environment: EnvironmentMaps;

  constructor(private readonly device: GLDevice) {
    this.environment = device.cache.shared(EnvironmentMaps);
    const p = (this.program = new Program(device, 'sky', SKY_VERTEX, SKY_FRAGMENT));
    p.use();
    device.gl.uniform1i(p.uniform('uEnvironment'), ENVIRONMENT_UNIT);
  }

  /**
   * Draws the sky over the whole viewport at the far plane, with the render state applied (the
   * depth test keeps it behind what was drawn, the stencil inside the pass's mirror); projected
   * onto the ground when `ground` has a height (skybox-height).
   */
  draw(viewProjection: ReadonlyMat4, reflection: ReadonlyMat4, cameraPosition: ReadonlyVec3, lighting: LightingSettings, ground: GroundProjection): void {
    const gl = this.device.gl;
    const p = this.program;
    p.use();
    mat4.invert(renderedFromClip, viewProjection);
    environmentFromRendered(environmentFrame, reflection, lighting.environmentRotation);
    gl.uniformMatrix4fv(p.uniform('uRenderedFromClip'), false, renderedFromClip);
    gl.uniformMatrix3fv(p.uniform('uEnvironmentFrame'), false, environmentFrame);
    gl.uniform3fv(p.uniform('uCameraPosition'), cameraPosition);
    const height = ground.height > 0 ? ground.height : 0;
    gl.uniform1f(p.uniform('uGroundHeight'), height);
    if (height > 0) {
      mat4.invert(worldFromRendered, reflection);
      environmentFromRendered(environmentFromWorld, IDENTITY, lighting.environmentRotation);
      gl.uniformMatrix4fv(p.uniform('uWorldFromRendered'), false, worldFromRendered);
      gl.uniformMatrix3fv(p.uniform('uEnvironmentFromWorld'), false, environmentFromWorld);
      gl.uniform4f(p.uniform('uGroundCenter'), ground.centerX, ground.groundY + height, ground.centerZ, ground.radius);
    }
    gl.uniform1f(p.uniform('uEnvironmentIntensity'), lighting.environmentIntensity * this.environment.skyRadianceScale);
    gl.uniform1f(p.uniform('uExposure'), lighting.exposure);
    gl.uniform1i(p.uniform('uToneMapping'), TONE_MAPPING_INDEX[lighting.toneMapping]);
    // The sharpest level, 128² a face (a 0.7° texel), as it is: half a level more would mix in the
    // lobe of roughness 0.13 (a halo round the sun).
    gl.uniform1f(p.uniform('uBlur'), 0);
    this.environment.bindSky();
    this.device.state.bindVertexArray(null);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  /** Deletes the program; safe to call twice. */
  dispose(): void {
    this.program.dispose();
  }
}
