/**
 * The most punctual lights (KHR_lights_punctual) shaded at once. Each costs every lit pixel of
 * every pass a BRDF evaluation (the sun's, without its shadow taps), and the uniform arrays
 * stay far below WebGL2's minimum of 224 fragment vectors; a model with more gets a warning
 * and its first eight, in the file's node order.
 */
export const MAX_PUNCTUAL_LIGHTS = 8;

/** KHR_lights_punctual's three kinds. */
export type PunctualLightType = 'directional' | 'point' | 'spot';

/** A light a glTF model brings (KHR_lights_punctual), in its node's frame: it shines down the node's −Z. */
export interface PunctualLight {
  readonly name: string;
  readonly type: PunctualLightType;
  /** Linear RGB. */
  readonly color: readonly [number, number, number];
  /** Candela (point, spot: lm/sr) or lux (directional), as the extension defines them. */
  readonly intensity: number;
  /** Past this distance a point or spot light gives nothing (smoothly: (1 − (d/range)⁴) / d²); null: no cut-off, 1/d². */
  readonly range: number | null;
  /** Radians from the spot's axis: full intensity inside `innerConeAngle`, none past `outerConeAngle`. */
  readonly innerConeAngle: number;
  readonly outerConeAngle: number;
  /** The node it hangs on (an index into the model's `nodes`). */
  readonly node: number;
}

/**
 * The punctual lights of a frame in world space, packed as the shaders take them (the
 * renderer's `punctualLights`; a `<planar-mirror>` fills it from its model each frame, and
 * `GLTFModel.addLightsTo` fills it from script). Lights are packed, and shaded, by code that
 * comes with the glTF loader's lazily loaded chunk (punctual-light-packing.ts), so a page
 * without such a model does not load it. The reflected passes carry them through their reflection in the shader, so a mirror shows the
 * model lit as a mirror image would be, as the sun is (TECHNIQUE.md, stage 1).
 */
export class PunctualLightSet {
  /** Lights in use: the first `count` of each array. */
  count = 0;
  /** Bumped by every change: programs upload the arrays again only then. */
  version = 0;
  /** Per light: world position, w the type (0 directional, 1 point, 2 spot). */
  readonly positions = new Float32Array(4 * MAX_PUNCTUAL_LIGHTS);
  /** Per light: the unit direction it shines in (world), w its range (0: none). */
  readonly directions = new Float32Array(4 * MAX_PUNCTUAL_LIGHTS);
  /** Per light: colour times intensity, linear RGB (w unused). */
  readonly colors = new Float32Array(4 * MAX_PUNCTUAL_LIGHTS);
  /** Per light: the spot's angular scale and offset (KHR_lights_punctual's): 1 / (cos inner − cos outer), −cos outer · scale. */
  readonly cones = new Float32Array(2 * MAX_PUNCTUAL_LIGHTS);

  /** Empties the set. */
  clear(): void {
    if (this.count === 0) return;
    this.count = 0;
    this.version++;
  }
}
