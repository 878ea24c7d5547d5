import type { GLTFJSON } from './gltf-json.js';

let draco: Promise<unknown> | null = null;
let meshopt: Promise<unknown> | null = null;

/**
 * Draco's decoder (draco3dgltf, the glTF build: a 190 KB wasm), made on the first file that needs
 * it and kept for the page. In a browser its wasm comes from beside the chunk (the no-build
 * bundle inlines it); in Node the module finds its own file.
 */
function dracoDecoder(): Promise<unknown> {
  draco ??= (async () => {
    const [{ default: createDecoderModule }, { default: wasmURL }] = await Promise.all([
      import('draco3dgltf/draco_decoder_gltf_nodejs.js'),
      import('draco3dgltf/draco_decoder_gltf.wasm?url'),
    ]);
    // The browser build has no Node types: look for `process` without naming its type.
    const { process: node } = globalThis as { process?: { versions?: { node?: string } } };
    const inNode = typeof node?.versions?.node === 'string';
    return createDecoderModule(inNode ? {} : { locateFile: () => wasmURL });
  })();
  // A failed start (the wasm did not load) may be tried again by the next file.
  draco.catch(() => { draco = null; });
  return draco;
}

/** meshoptimizer's decoder (its wasm is inside the module), ready on the first file that needs it. */
function meshoptDecoder(): Promise<unknown> {
  meshopt ??= import('meshoptimizer/decoder').then(async ({ MeshoptDecoder }) => {
    await MeshoptDecoder.ready;
    return MeshoptDecoder;
  });
  meshopt.catch(() => { meshopt = null; });
  return meshopt;
}

/**
 * The decoders a document's extensions need, as gltf-transform's `registerDependencies` takes
 * them; a file without compressed geometry loads neither.
 */
export async function decodersFor(json: GLTFJSON): Promise<Record<string, unknown>> {
  const used = Array.isArray(json.extensionsUsed) ? json.extensionsUsed : [];
  const dependencies: Record<string, unknown> = {};
  const [dracoModule, meshoptModule] = await Promise.all([
    used.includes('KHR_draco_mesh_compression') ? dracoDecoder() : null,
    used.includes('EXT_meshopt_compression') ? meshoptDecoder() : null,
  ]);
  if (dracoModule !== null) dependencies['draco3d.decoder'] = dracoModule;
  if (meshoptModule !== null) dependencies['meshopt.decoder'] = meshoptModule;
  return dependencies;
}
