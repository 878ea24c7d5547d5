import type { ReadonlyVec3 } from 'gl-matrix';
import { MAX_PUNCTUAL_LIGHTS, type PunctualLight, type PunctualLightSet, type PunctualLightType } from './punctual-lights.js';

// Imported by GLTFModel.addLightsTo only, so it travels in the glTF pipeline's lazy chunk: the
// entry keeps the set's arrays (the renderer's), not the code that fills them.

const TYPE_CODES: Readonly<Record<PunctualLightType, number>> = { directional: 0, point: 1, spot: 2 };

/** Appends `light` to `set` at `position`, shining along the unit `direction` (both world); ignored past `MAX_PUNCTUAL_LIGHTS` (8). */
export function addPunctualLight(set: PunctualLightSet, light: PunctualLight, position: ReadonlyVec3, direction: ReadonlyVec3): void {
  const i = set.count;
  if (i >= MAX_PUNCTUAL_LIGHTS) return;
  set.positions.set(position, 4 * i);
  set.positions[4 * i + 3] = TYPE_CODES[light.type];
  set.directions.set(direction, 4 * i);
  set.directions[4 * i + 3] = light.range ?? 0;
  const [r, g, b] = light.color;
  set.colors[4 * i] = r * light.intensity;
  set.colors[4 * i + 1] = g * light.intensity;
  set.colors[4 * i + 2] = b * light.intensity;
  const outer = Math.cos(light.outerConeAngle);
  const scale = 1 / Math.max(1e-3, Math.cos(light.innerConeAngle) - outer);
  set.cones[2 * i] = light.type === 'spot' ? scale : 0;
  set.cones[2 * i + 1] = light.type === 'spot' ? -outer * scale : 1;
  set.count = i + 1;
  set.version++;
}
