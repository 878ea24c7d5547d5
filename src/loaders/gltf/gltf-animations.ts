import type { Animation, Node } from '@gltf-transform/core';
import { AnimationClip, type AnimationChannel, type AnimationPath } from '../../animation/animation-clip.js';
import type { NodeTree } from '../../animation/node-tree.js';
import type { Interpolation } from '../../animation/sampler.js';
import { quoteText } from '../../text/quote-text.js';
import { toFloat32, type ComponentArray } from './accessor-arrays.js';
import { jsonText } from './gltf-checks.js';
import type { GLTFJSON } from './gltf-json.js';

const PATHS: readonly string[] = ['translation', 'rotation', 'scale', 'weights'];
const INTERPOLATIONS: readonly string[] = ['LINEAR', 'STEP', 'CUBICSPLINE'];
/** Channels an animation may have: a rig of 300 joints animating all three paths is under a thousand. */
export const MAX_ANIMATION_CHANNELS = 4096;
const FLOAT = 5126;

// A bad animation is left out with a problem sentence (an `error` event from the element, a
// console warning), not refused with the model: the file's meshes and materials are sound, and
// a rest pose shows the author what arrived. Channels glTF says to ignore (no target node, a
// path of an extension) are dropped quietly.

interface AnimationJSON {
  name?: unknown;
  channels?: { sampler?: unknown; target?: { node?: unknown; path?: unknown } }[];
  samplers?: { input?: unknown; output?: unknown; interpolation?: unknown }[];
}

/** What {@link dropUnreadableAnimations} kept: each kept animation's index in the file. */
export interface KeptAnimations {
  readonly fileIndices: readonly number[];
  readonly problems: string[];
}

/**
 * Before the parser reads the JSON: takes out of `json.animations` every animation whose JSON
 * names what does not exist or is not glTF's (a sampler, accessor or node index, a path, an
 * interpolation, an input that is not float times), so the parser never follows a broken index,
 * and the channels glTF says to ignore. Changes `json` in place.
 */
export function dropUnreadableAnimations(json: GLTFJSON): KeptAnimations {
  const problems: string[] = [];
  const fileIndices: number[] = [];
  const list = json.animations;
  if (list === undefined) return { fileIndices, problems };
  if (!Array.isArray(list)) {
    problems.push(`animations is ${jsonText(list)}, not an array: no animation is played`);
    delete json.animations;
    return { fileIndices, problems };
  }
  const kept: AnimationJSON[] = [];
  list.forEach((value: unknown, a: number) => {
    const problem = jsonProblem(json, value);
    if (problem !== null) {
      problems.push(`${animationLabel(value, a)} is left out (the model is drawn without it): ${problem}`);
      return;
    }
    const animation = value as AnimationJSON;
    animation.channels = animation.channels!.filter((channel) => channel.target!.node !== undefined && PATHS.includes(channel.target!.path as string));
    kept.push(animation);
    fileIndices.push(a);
  });
  json.animations = kept;
  return { fileIndices, problems };
}

function jsonProblem(json: GLTFJSON, value: unknown): string | null {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) return 'it is not an object';
  const animation = value as AnimationJSON;
  const samplers = animation.samplers;
  const channels = animation.channels;
  if (!Array.isArray(samplers) || !Array.isArray(channels)) return 'its channels and samplers must be arrays';
  if (channels.length > MAX_ANIMATION_CHANNELS) return `it has ${channels.length} channels, over the limit of ${MAX_ANIMATION_CHANNELS}`;
  const accessors = json.accessors ?? [];
  const nodes = (json.nodes ?? []).length;
  for (let s = 0; s < samplers.length; s++) {
    const sampler = samplers[s];
    if (sampler === null || typeof sampler !== 'object') return `sampler ${s} is not an object`;
    for (const key of ['input', 'output'] as const) {
      if (!isIndex(sampler[key], accessors.length)) return `sampler ${s}'s ${key} names accessor ${jsonText(sampler[key])}, which does not exist (there are ${accessors.length})`;
    }
    if (sampler.interpolation !== undefined && !INTERPOLATIONS.includes(sampler.interpolation as string)) {
      return `sampler ${s}'s interpolation is ${jsonText(sampler.interpolation)}, not LINEAR, STEP or CUBICSPLINE`;
    }
    const input = accessors[sampler.input as number];
    if (input.componentType !== FLOAT || input.type !== 'SCALAR') return `sampler ${s}'s input (accessor ${sampler.input}) is not float SCALAR times`;
  }
  for (let c = 0; c < channels.length; c++) {
    const channel = channels[c];
    if (channel === null || typeof channel !== 'object' || channel.target === null || typeof channel.target !== 'object') return `channel ${c} has no target object`;
    if (!isIndex(channel.sampler, samplers.length)) return `channel ${c} names sampler ${jsonText(channel.sampler)}, which does not exist (there are ${samplers.length})`;
    const node = channel.target.node;
    if (node !== undefined && !isIndex(node, nodes)) return `channel ${c} targets node ${jsonText(node)}, which does not exist (there are ${nodes})`;
  }
  return null;
}

/**
 * The parsed document's animations as clips, checked against the spec: times finite, from 0 up
 * and strictly increasing; an output of as many values as the times ask for (three times as many
 * for CUBICSPLINE: in-tangent, value, out-tangent), finite; a weights channel only on a node with
 * morph targets, as many values a key as it has targets. An animation failing any of it is left
 * out with a problem naming it, the channel and the reason; rotations are normalised. An
 * unnamed animation is named `animation_<its index in the file>`.
 */
export function readAnimations(
  animations: readonly Animation[],
  kept: KeptAnimations,
  fileNodes: readonly Node[],
  nodeIndex: ReadonlyMap<Node, number>,
  nodes: NodeTree,
  problems: string[],
): AnimationClip[] {
  const clips: AnimationClip[] = [];
  animations.forEach((animation, k) => {
    const label = animationLabel({ name: animation.getName() }, kept.fileIndices[k] ?? k);
    const channels: AnimationChannel[] = [];
    const fileChannels = animation.listChannels();
    for (let c = 0; c < fileChannels.length; c++) {
      const result = readChannel(fileChannels[c], nodeIndex, nodes);
      if (typeof result === 'string') {
        problems.push(`${label} is left out (the model is drawn without it): channel ${c} (${fileChannels[c].getTargetPath()} of node ${nodeLabel(fileChannels[c].getTargetNode(), fileNodes)}): ${result}`);
        return;
      }
      if (result) channels.push(result);
    }
    // An unnamed animation is named after its index, as other viewers name it, so it can be chosen.
    clips.push(new AnimationClip(animation.getName() || `animation_${kept.fileIndices[k] ?? k}`, channels));
  });
  return clips;
}

function readChannel(channel: ReturnType<Animation['listChannels']>[number], nodeIndex: ReadonlyMap<Node, number>, nodes: NodeTree): AnimationChannel | string | null {
  const target = channel.getTargetNode();
  const sampler = channel.getSampler();
  const node = target === null ? undefined : nodeIndex.get(target);
  if (node === undefined || sampler === null) return null;
  const path = channel.getTargetPath() as AnimationPath;
  const input = sampler.getInput();
  const output = sampler.getOutput();
  if (input === null || output === null) return 'its sampler has no input or output';
  const times = input.getArray() as Float32Array | null;
  if (times === null || times.length === 0) return 'its sampler has no key times';
  for (let i = 0; i < times.length; i++) {
    if (!Number.isFinite(times[i]) || times[i] < 0) return `key time ${i} is ${times[i]}: times must be finite and 0 or more`;
    if (i > 0 && !(times[i] > times[i - 1])) return `key time ${i} (${times[i]}) is not after key time ${i - 1} (${times[i - 1]}): times must increase`;
  }
  const interpolation = sampler.getInterpolation() as Interpolation;
  const components = path === 'weights' ? (nodes.weights[node]?.length ?? 0) : path === 'rotation' ? 4 : 3;
  if (components === 0) return 'the node has no morph targets for weights to drive';
  const array = output.getArray() as ComponentArray | null;
  const values = array === null ? new Float32Array(0) : toFloat32(array, output.getNormalized());
  const perKey = components * (interpolation === 'CUBICSPLINE' ? 3 : 1);
  if (values.length !== times.length * perKey) {
    return `the sampler's output has ${values.length} numbers where its ${times.length} key times ask for ${times.length * perKey} (${perKey} a key${interpolation === 'CUBICSPLINE' ? ': in-tangent, value, out-tangent' : ''})`;
  }
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) return `output value ${i} is ${values[i]}, not a finite number`;
  if (path === 'rotation' && interpolation !== 'CUBICSPLINE') normalizeQuaternions(values);
  return { node, path, sampler: { times, values, interpolation, components, rotation: path === 'rotation' } };
}

function normalizeQuaternions(values: Float32Array): void {
  for (let i = 0; i < values.length; i += 4) {
    const length = Math.hypot(values[i], values[i + 1], values[i + 2], values[i + 3]);
    if (length > 0) for (let k = 0; k < 4; k++) values[i + k] /= length;
    else values[i + 3] = 1;
  }
}

function animationLabel(value: unknown, index: number): string {
  const name = (value as { name?: unknown } | null)?.name;
  return `animation ${index}${typeof name === 'string' && name !== '' ? ` (${quoteText(name)})` : ''}`;
}

/** A node as the file numbers it (the parser keeps the file's order), with its name. */
function nodeLabel(node: Node | null, fileNodes: readonly Node[]): string {
  if (node === null) return '(none)';
  const name = node.getName();
  return `${fileNodes.indexOf(node)}${name ? ` ${quoteText(name)}` : ''}`;
}

const isIndex = (value: unknown, length: number): boolean => Number.isInteger(value) && (value as number) >= 0 && (value as number) < length;
