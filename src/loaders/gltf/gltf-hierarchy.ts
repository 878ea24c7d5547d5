import type { GLTFJSON } from './gltf-json.js';

/** How deep and how many nodes a file may have: {@link checkHierarchy}'s limits. */
export interface HierarchyLimits {
  readonly maxNodes: number;
  readonly maxNodeDepth: number;
}

/** The node tree of a file that {@link checkHierarchy} accepted. */
export interface Hierarchy {
  /** The nodes that are drawn, each once: the default scene's trees (every tree when the file has no scene). */
  readonly drawn: Int32Array;
}

/**
 * Checks the node hierarchy from the JSON, in time linear in the nodes and their child lists, with
 * no recursion (a chain of 100,000 nodes is one loop, not 100,000 stack frames): at most
 * `maxNodes` nodes; each node one parent at most, never itself and never the same child twice;
 * no cycles; no node deeper than `maxNodeDepth` (a root is at depth 1); every scene listing root
 * nodes, each once. Then lists the nodes drawn.
 *
 * @param fail throws a PlanarMirrorError with the problem (the caller names the file)
 */
export function checkHierarchy(json: GLTFJSON, limits: HierarchyLimits, fail: (problem: string) => never): Hierarchy {
  const nodes = json.nodes ?? [];
  const count = nodes.length;
  if (count > limits.maxNodes) fail(`it has ${count} nodes, over the limit of ${limits.maxNodes} (maxNodes)`);
  const parents = new Int32Array(count).fill(-1);
  for (let n = 0; n < count; n++) {
    const children = childrenOf(json, n);
    for (let i = 0; i < children.length; i++) {
      const c = children[i];
      if (c === n) fail(`node ${n} lists itself as its child: nodes must form trees`);
      if (parents[c] === n) fail(`node ${n} lists node ${c} as its child twice`);
      if (parents[c] !== -1) fail(`node ${c} has two parents (nodes ${parents[c]} and ${n}): nodes must form trees`);
      parents[c] = n;
    }
  }
  // Depths by a walk down from the roots: each node is reached once, from its one parent, so a
  // node never reached lies on a cycle (following its parents never ends at a root).
  const depth = new Int32Array(count);
  const queue = new Int32Array(count);
  let tail = 0;
  for (let n = 0; n < count; n++) {
    if (parents[n] === -1) {
      depth[n] = 1;
      queue[tail++] = n;
    }
  }
  for (let head = 0; head < tail; head++) {
    const n = queue[head];
    const children = childrenOf(json, n);
    for (let i = 0; i < children.length; i++) {
      const c = children[i];
      depth[c] = depth[n] + 1;
      if (depth[c] > limits.maxNodeDepth) fail(`node ${c} is nested ${depth[c]} deep, over the limit of ${limits.maxNodeDepth} (maxNodeDepth)`);
      queue[tail++] = c;
    }
  }
  if (tail < count) {
    let n = 0;
    while (depth[n] !== 0) n++;
    fail(`node ${n} is its own ancestor (its parents form a cycle): nodes must form trees`);
  }
  const scenes = json.scenes ?? [];
  const listed = new Int32Array(count).fill(-1);
  for (let s = 0; s < scenes.length; s++) {
    const roots = (scenes[s].nodes ?? []) as number[];
    for (let i = 0; i < roots.length; i++) {
      const r = roots[i];
      if (listed[r] === s) fail(`scenes[${s}].nodes lists node ${r} twice`);
      if (parents[r] !== -1) fail(`scenes[${s}].nodes lists node ${r}, a child of node ${parents[r]}: a scene lists root nodes`);
      listed[r] = s;
    }
  }
  const sceneIndex = typeof json.scene === 'number' ? json.scene : scenes.length > 0 ? 0 : -1;
  if (sceneIndex < 0) return { drawn: queue };
  // The default scene's trees, walked down from its roots in the same way.
  const drawn = new Int32Array(count);
  let drawnCount = 0;
  for (const root of (scenes[sceneIndex].nodes ?? []) as number[]) drawn[drawnCount++] = root;
  for (let head = 0; head < drawnCount; head++) {
    const children = childrenOf(json, drawn[head]);
    for (let i = 0; i < children.length; i++) drawn[drawnCount++] = children[i];
  }
  return { drawn: drawn.subarray(0, drawnCount) };
}

const NONE: readonly number[] = [];

/** A node's child list (checked to be indices already, by checkStructure). */
function childrenOf(json: GLTFJSON, n: number): readonly number[] {
  return (json.nodes![n].children as number[] | undefined) ?? NONE;
}
