import { srgbToLinear } from '../math/brdf.js';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import type { Renderer } from '../render/renderer.js';
import { groundProjectionRadius } from '../scene/ground-projection.js';
import { defaultLighting, type LightingSettings } from '../scene/lighting.js';
import type { GivenColor } from './attribute-types.js';
import type { Background } from './attribute-value-types.js';

/**
 * What the page chose for the scene's look (background, exposure, the environment's intensity,
 * the sun): the attribute table's rows set it (its defaults are theirs, and the lighting's
 * defaults core's), {@link copyTo} gives it to the renderer each frame.
 */
export class SceneLook {
  background!: Background;
  readonly lighting: LightingSettings = defaultLighting();
  /** The sun's colour as given (lighting.sunColor is its linear RGB). */
  sunColor!: GivenColor;
  /** Unit vector towards the sun. */
  readonly sunDirection: [number, number, number] = [0, 0, 0];
  /** `model-lights`: whether the `src` model's own lights (KHR_lights_punctual) shade the scene. */
  modelLights: 'on' | 'off' = 'on';
  /** `skybox-height`, metres: the sky projected onto the ground from this height (0: at infinity). */
  skyboxHeight = 0;

  /** A light has no alpha: a translucent colour's alpha is ignored. */
  setSunColor(color: GivenColor): void {
    const [r, g, b] = color.rgba;
    this.sunColor = color;
    this.lighting.sunColor.splice(0, 3, srgbToLinear(r), srgbToLinear(g), srgbToLinear(b));
  }

  setSunDirection(v: readonly number[]): void {
    const length = Math.hypot(v[0], v[1], v[2]);
    this.sunDirection[0] = v[0] / length;
    this.sunDirection[1] = v[1] / length;
    this.sunDirection[2] = v[2] / length;
  }

  /**
   * The `src` model's lights into the renderer's set, as the model stands now (after its pose),
   * or none with `model-lights="off"` (no allocation: frame loop).
   */
  copyModelLights(renderer: Renderer, model: GLTFModel | null): void {
    const lights = renderer.punctualLights;
    if (lights.count === 0 && (model === null || model.lights.length === 0 || this.modelLights === 'off')) return;
    lights.clear();
    if (model !== null && this.modelLights === 'on') model.addLightsTo(lights);
  }

  /** The background and light into the renderer (no allocation: frame loop). */
  copyTo(renderer: Renderer): void {
    const settings = renderer.settings;
    const from = this.lighting;
    const to = settings.lighting;
    for (let i = 0; i < 4; i++) settings.clearColor[i] = this.background.clearColor[i];
    settings.sky = this.background.sky;
    for (let i = 0; i < 3; i++) to.sunColor[i] = from.sunColor[i];
    to.sunIntensity = from.sunIntensity;
    to.shadowIntensity = from.shadowIntensity;
    to.environmentIntensity = from.environmentIntensity;
    to.environmentRotation = from.environmentRotation;
    to.exposure = from.exposure;
    to.toneMapping = from.toneMapping;
    to.shadowSoftness = from.shadowSoftness;
    renderer.light.setDirection(this.sunDirection);
  }

  /**
   * skybox-height's projection into the renderer: onto the floor mirror's plane at `groundY`,
   * centred under the camera's `target`, its dome 10 `framedDistance`s out (no allocation: frame loop).
   */
  copyGroundProjection(renderer: Renderer, groundY: number, target: readonly number[], framedDistance: number): void {
    const ground = renderer.settings.groundProjection;
    ground.height = this.skyboxHeight;
    ground.groundY = groundY;
    ground.centerX = target[0];
    ground.centerZ = target[2];
    ground.radius = groundProjectionRadius(framedDistance, this.skyboxHeight);
  }
}
