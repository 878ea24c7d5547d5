import { mat4, vec3, type ReadonlyMat4 } from 'gl-matrix';
import type { NodeTree } from '../../animation/node-tree.js';
import { addPunctualLight } from '../../scene/punctual-light-packing.js';
import type { PunctualLight, PunctualLightSet } from '../../scene/punctual-lights.js';

const lightWorld = mat4.create();
const lightPosition = vec3.create();
const lightDirection = vec3.create();

/**
 * Adds a model's node lights to `out` in world space, under `model` and the nodes' pose now
 * (allocates nothing: the element calls it every frame).
 */
export function addModelLights(out: PunctualLightSet, lights: readonly PunctualLight[], nodes: NodeTree, model: ReadonlyMat4): void {
  for (let i = 0; i < lights.length; i++) {
    const light = lights[i];
    nodes.worldInto(lightWorld, light.node);
    mat4.multiply(lightWorld, model, lightWorld);
    vec3.set(lightPosition, lightWorld[12], lightWorld[13], lightWorld[14]);
    // The node's −Z, through its world matrix (directions ignore translation).
    vec3.set(lightDirection, -lightWorld[8], -lightWorld[9], -lightWorld[10]);
    vec3.normalize(lightDirection, lightDirection);
    addPunctualLight(out, light, lightPosition, lightDirection);
  }
}
