/**
 * The light rig of the lit shader: a hemisphere light (sky and ground colours, linear RGB,
 * times `hemisphereIntensity`) and the directional light (white times `directionalIntensity`,
 * also scaling the specular highlight).
 */
export interface LightingSettings {
  sky: [number, number, number];
  ground: [number, number, number];
  hemisphereIntensity: number;
  directionalIntensity: number;
}

/** The default rig (the values the shader always used). */
export function defaultLighting(): LightingSettings {
  return { sky: [0.4, 0.4, 0.44], ground: [0.08, 0.08, 0.08], hemisphereIntensity: 1, directionalIntensity: 1.6 };
}
