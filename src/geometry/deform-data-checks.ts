import type { MeshData } from './mesh-data.js';

/**
 * Checks a MeshData's skinning and morph arrays (what checkMeshData leaves to this): joints as
 * Uint16Array and weights as Float32Array, four a vertex, in pairs (JOINTS_1 only with JOINTS_0);
 * morph targets as an array of { positions, normals?, tangents? }, three floats a vertex each,
 * every target with the same kinds of delta.
 */
export function checkDeformData(data: MeshData, vertexCount: number, fail: (what: string) => never): void {
  const sets = [['joints', 'weights'], ['joints1', 'weights1']] as const;
  for (const [joints, weights] of sets) {
    const j = data[joints];
    const w = data[weights];
    if (j === undefined && w === undefined) continue;
    if (!(j instanceof Uint16Array) || j.length !== vertexCount * 4) fail(`${joints} must be a Uint16Array of four joint indices a vertex (${vertexCount * 4} numbers)`);
    if (!(w instanceof Float32Array) || w.length !== vertexCount * 4) fail(`${weights} must be a Float32Array of four weights a vertex (${vertexCount * 4} numbers)`);
  }
  if (data.joints1 !== undefined && data.joints === undefined) fail('joints1 needs joints (a second set of four only adds to the first)');
  const targets = data.morphTargets;
  if (targets === undefined) return;
  if (!Array.isArray(targets)) fail('morphTargets must be an array of { positions, normals?, tangents? }');
  const kinds = (t: { normals?: unknown; tangents?: unknown }) => `${t.normals !== undefined} ${t.tangents !== undefined}`;
  targets.forEach((target, t) => {
    for (const key of ['positions', 'normals', 'tangents'] as const) {
      const deltas = target?.[key];
      if (deltas === undefined && key !== 'positions') continue;
      if (!(deltas instanceof Float32Array) || deltas.length !== vertexCount * 3) fail(`morphTargets[${t}].${key} must be a Float32Array of xyz deltas, one per vertex (${vertexCount * 3} numbers)`);
    }
    if (kinds(target) !== kinds(targets[0])) fail(`morphTargets[${t}] has other deltas than morphTargets[0] (every target needs the same: positions, and normals and tangents for all or none)`);
    if (target.tangents !== undefined && target.normals === undefined) fail(`morphTargets[${t}] has tangent deltas without normal deltas`);
  });
}
