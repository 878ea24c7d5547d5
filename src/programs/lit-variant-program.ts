import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import { LIT_FRAGMENT, LIT_FRAGMENT_DISCARD, LIT_VERTEX } from '../shaders/lit-shader.js';
import { withDefines } from '../shaders/shader-defines.js';
import { FEATURE_DEFINES } from './physical-features.js';
import { extensionCode } from '../extension-code.js';

/** Bits of a variant's index in LitProgram's list (bits 16 to 128: physical-features.ts). */
export const DISCARDS = 1;
export const DEFORMS = 2;
export const INSTANCES = 4;
/** With KHR_lights_punctual's lights (punctual-chunk.ts): compiled only when a frame has some. */
export const PUNCTUAL = 8;
/**
 * Bits 256 and 512: the tone curve (TONE_MAPPING_INDEX), compiled in rather than chosen by a
 * uniform: a software rasterizer runs every branch of a uniform `if` for every pixel, and the
 * four curves cost a quarter of a frame of lit pixels there.
 */
export const TONE_SHIFT = 8;
export const TONE_BITS = 3 << TONE_SHIFT;
/**
 * A draw with no texture, no vertex colours and none of the extensions' paths: the map
 * branches, texture coordinates, colours and tangent frame are compiled out (lit-shader.ts's
 * BARE), since a software rasterizer runs the untaken branches of uniform `if`s for every pixel.
 */
export const BARE = 1024;
/**
 * A draw whose maps all read the first uv set, none a normal map, with no vertex colours and
 * none of the extensions' paths: only that uv set is passed on (lit-shader.ts's LEAN), not the
 * second set, the colours or the tangent frame. A software rasterizer sets up and interpolates
 * every varying of every triangle: a textured model's 24 floats become 12.
 */
export const LEAN = 2048;
/**
 * With INSTANCES: a gathered draw's copies (render/copy-groups.ts), each naming its slot in the
 * copy table (render/copy-table.ts), whose matrices are world matrices and whose draw matrix is
 * the identity: the shader fetches the slot's matrix, leaves the draw's matrices out, and takes
 * each copy's colour, metalness and roughness from its matrix's fourth row.
 */
export const COPIES = 4096;
/**
 * A draw whose normal map is object-space (scene/baked-normals.ts: a simplified level shading
 * with its full mesh's baked normals): the map replaces the interpolated normal, through the
 * model's normal matrix, and no tangent frame is needed (with LEAN, only the first uv set is
 * passed on).
 */
export const OBJECT_NORMALS = 8192;
export const VARIANT_COUNT = 16384;
/** Gathered copies: INSTANCES | COPIES. */
export const GATHERED = (INSTANCES | COPIES) as 4100;
/** How a draw's copies are placed: 0 (one copy), INSTANCES (an instanced mesh's), GATHERED. */
export type Instancing = 0 | typeof INSTANCES | typeof GATHERED;
/**
 * Which vertex inputs a draw passes to its pixels: {@link BARE}, {@link LEAN}, or 0 for all;
 * with {@link OBJECT_NORMALS} (not with BARE) for an object-space normal map.
 */
export type VertexInputs = 0 | typeof BARE | typeof LEAN | typeof OBJECT_NORMALS | typeof LEAN_OBJECT_NORMALS;
/** LEAN | OBJECT_NORMALS: a level's textured draw with baked normals. */
export const LEAN_OBJECT_NORMALS = (LEAN | OBJECT_NORMALS) as 10240;

/** A variant's name in shader errors, from its bits. */
function variantLabel(index: number): string {
  const traits = [index & DEFORMS ? 'deform' : '', index & INSTANCES ? (index & COPIES ? 'gathered copies' : 'instanced') : '', index & DISCARDS ? 'discard' : '', index & PUNCTUAL ? 'punctual lights' : '', index & BARE ? 'bare' : '', index & LEAN ? 'lean' : '', index & OBJECT_NORMALS ? 'object-space normals' : ''];
  for (const [bit, name] of FEATURE_DEFINES) traits.push(index & bit ? name.toLowerCase() : '');
  const named = traits.filter(Boolean);
  return named.length ? `lit (${named.join(', ')})` : 'lit';
}

/**
 * The program of lit variant `index` (LitProgram's bits), linked; `deferred`: its compile is not
 * waited for (Program's `settled`, gl/warm-budget.ts).
 */
export function litVariantProgram(device: GLDevice, index: number, deferred: boolean): Program {
  const inputs = index & BARE ? 'BARE' : index & LEAN ? 'LEAN' : '';
  const defines = [index & DEFORMS ? 'DEFORM' : '', index & INSTANCES ? 'INSTANCED' : '', index & COPIES ? 'COPIES' : '', inputs].filter(Boolean);
  const vertex = withDefines(LIT_VERTEX, ...defines);
  let fragment = withDefines(index & DISCARDS ? LIT_FRAGMENT_DISCARD : LIT_FRAGMENT, `TONE_MAPPING_FIXED ${(index & TONE_BITS) >> TONE_SHIFT}`, ...(inputs ? [inputs] : []), ...(index & COPIES ? ['COPIES'] : []), ...(index & OBJECT_NORMALS ? ['OBJECT_NORMALS'] : []));
  const features = litFeatures(index);
  // The extensions' maps take slots 5 to 13.
  if (features !== 0) fragment = withDefines(fragment, 'MAP_SLOTS 14', ...FEATURE_DEFINES.filter(([bit]) => features & bit).map(([, name]) => name));
  return new Program(device, variantLabel(index), vertex, index & PUNCTUAL ? extensionCode.punctual!.lit(fragment) : fragment, deferred);
}

/** The material-extension bits of variant `index` (physical-features.ts). */
export function litFeatures(index: number): number {
  return index & ~(DISCARDS | DEFORMS | INSTANCES | COPIES | PUNCTUAL | TONE_BITS | BARE | LEAN | OBJECT_NORMALS);
}
