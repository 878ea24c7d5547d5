import type { Node } from '@gltf-transform/core';
import type { Light } from '@gltf-transform/extensions';
import { MAX_PUNCTUAL_LIGHTS, type PunctualLight } from '../../scene/punctual-lights.js';

/**
 * The KHR_lights_punctual lights on a document's nodes, in node order, each with its node's
 * index; past {@link MAX_PUNCTUAL_LIGHTS} they are cut, with a problem saying so.
 */
export function readLights(nodes: readonly Node[], nodeIndex: ReadonlyMap<Node, number>, problems: string[]): PunctualLight[] {
  const lights: PunctualLight[] = [];
  let found = 0;
  for (const node of nodes) {
    const light = node.getExtension<Light>('KHR_lights_punctual');
    if (light === null) continue;
    found++;
    if (lights.length === MAX_PUNCTUAL_LIGHTS) continue;
    const [r, g, b] = light.getColor();
    const range = light.getRange();
    lights.push({
      name: light.getName(),
      type: light.getType() as PunctualLight['type'],
      color: [r, g, b],
      intensity: Math.max(0, light.getIntensity()),
      // The extension requires a range above 0: another is read as none.
      range: typeof range === 'number' && range > 0 ? range : null,
      innerConeAngle: light.getInnerConeAngle(),
      outerConeAngle: light.getOuterConeAngle(),
      node: nodeIndex.get(node) ?? 0,
    });
  }
  if (found > MAX_PUNCTUAL_LIGHTS) problems.push(`it has ${found} punctual lights; the first ${MAX_PUNCTUAL_LIGHTS} are shaded (at most ${MAX_PUNCTUAL_LIGHTS})`);
  return lights;
}
