import { parseOBJ, type ParseOBJOptions } from '../geometry/obj.js';
import { PlanarMirrorError } from '../errors.js';
import type { MeshObjectOptions } from './mesh-object.js';
import { MeshObject } from './mesh-object.js';

/**
 * Fetches an OBJ file and makes a scene object of it. Rejects with a PlanarMirrorError that
 * names the URL and, for malformed files, the line; files over the size or vertex limit are
 * refused before they are parsed.
 */
export async function loadOBJ(url: string, options: MeshObjectOptions & ParseOBJOptions = {}): Promise<MeshObject> {
  let response: Response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new PlanarMirrorError(`could not fetch OBJ ${JSON.stringify(url)}: ${String(error)}`);
  }
  if (!response.ok) throw new PlanarMirrorError(`could not fetch OBJ ${JSON.stringify(url)}: HTTP ${response.status}`);
  // Dev servers answer unknown paths with their HTML page and a 200.
  if ((response.headers.get('content-type') ?? '').includes('text/html')) {
    throw new PlanarMirrorError(`OBJ ${JSON.stringify(url)} answered with an HTML page, not an OBJ file`);
  }
  const declared = Number(response.headers.get('content-length') ?? 0);
  const limit = options.maxBytes ?? 32 * 1024 * 1024;
  if (declared > limit) {
    throw new PlanarMirrorError(`OBJ ${JSON.stringify(url)} is ${declared} bytes, over the ${limit}-byte limit`);
  }
  const text = await response.text();
  try {
    return new MeshObject(parseOBJ(text, options), options);
  } catch (error) {
    const message = error instanceof Error ? error.message.replace(/^planar-mirror:\s*/, '') : String(error);
    throw new PlanarMirrorError(`OBJ ${JSON.stringify(url)}: ${message}`);
  }
}
