/**
 * The scene's light: the sun (a directional light that casts the shadow map) and the
 * image-based light of the environment, and the exposure both are seen at. Colours are linear
 * RGB. The lit shader's BRDF divides Lambert by π, so a white matte surface facing the sun
 * shows `sunIntensity / π` of its colour from the sun, plus the environment's share.
 */
export interface LightingSettings {
  sunColor: [number, number, number];
  /** Irradiance of the sun (times `sunColor`), ≥ 0. */
  sunIntensity: number;
  /** How dark the sun's shadows are: 0 none, 1 full. */
  shadowIntensity: number;
  /** Scales the environment's light (diffuse and reflections), ≥ 0. */
  environmentIntensity: number;
  /**
   * Turns the environment (its light, its reflections and the sky) about +Y, in degrees,
   * right-handedly (+X towards −Z, counter-clockwise seen from above), as three.js's
   * `scene.environmentRotation.y`. 0: an equirectangular image's centre column lies towards +X.
   */
  environmentRotation: number;
  /** Scales everything before tone mapping, > 0. */
  exposure: number;
}

/** The default light: a white sun of intensity 4 with full shadows, the studio at 1 and unturned, exposure 1. */
export function defaultLighting(): LightingSettings {
  return { sunColor: [1, 1, 1], sunIntensity: 4, shadowIntensity: 1, environmentIntensity: 1, environmentRotation: 0, exposure: 1 };
}
