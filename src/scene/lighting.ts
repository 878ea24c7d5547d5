import type { ToneMapping } from '../math/tone-mapping.js';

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
  /** The curve from scene light to display (math/tone-mapping.ts): Khronos PBR Neutral by default. */
  toneMapping: ToneMapping;
  /**
   * How soft the sun's shadow edges are, 0..1: the shadow lookup's filter spans (1 + 2 s) / 3 of
   * its 3 x 3 texel box, one texel at 0 (hard), the whole box at 1 (the default, as model-viewer's).
   */
  shadowSoftness: number;
}

/** The default light: a white sun of intensity 4 with full, soft shadows, the studio at 1 and unturned, exposure 1, neutral tone mapping. */
export function defaultLighting(): LightingSettings {
  return { sunColor: [1, 1, 1], sunIntensity: 4, shadowIntensity: 1, environmentIntensity: 1, environmentRotation: 0, exposure: 1, toneMapping: 'neutral', shadowSoftness: 1 };
}

/** The shadow lookup's texel step for a map of `size` texels at `softness` (LightingSettings.shadowSoftness). */
export function shadowFilterTexel(size: number, softness: number): number {
  return (1 + 2 * softness) / (3 * size);
}
