import type { MeshMaterial } from './material.js';
import type { Texture } from './texture.js';

/** A small number per texture object, so a key names a texture by identity. */
const textureIds = new WeakMap<Texture, number>();
let nextTextureId = 1;

function textureId(texture: Texture): number {
  let id = textureIds.get(texture);
  if (id === undefined) {
    id = nextTextureId++;
    textureIds.set(texture, id);
  }
  return id;
}

/**
 * A string equal for two materials exactly when every field has the same value (numbers,
 * colours element by element, textures by identity), whatever objects hold them: static
 * batching merges the meshes of equal materials. Every own field is read, so a field added
 * to {@link MeshMaterial} later takes part without a change here. Built once per mesh when a
 * batch is made, never per frame. `leaveOut` names fields not to compare (the gathered draws'
 * per-copy fields).
 */
export function materialKey(material: MeshMaterial, leaveOut: ReadonlySet<string> | null = null): string {
  const record = material as unknown as Record<string, unknown>;
  const names = Object.keys(record).sort();
  let key = '';
  for (const name of names) {
    const value = record[name];
    if (value === undefined || leaveOut?.has(name)) continue;
    key += name + '=';
    if (value === null) key += '-';
    else if (typeof value === 'object' && 'length' in (value as object)) key += Array.prototype.join.call(value, ',');
    else if (typeof value === 'object') key += '#' + textureId(value as Texture);
    else key += String(value);
    key += ';';
  }
  return key;
}
