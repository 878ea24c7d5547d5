import type { BasisModule } from './basis-transcoder.js';

let basis: Promise<BasisModule> | null = null;

/**
 * The Basis Universal transcoder (vendored from three's build: a 57 KB script and a 527 KB
 * wasm), made on the first KTX2 texture and kept for the page, as the Draco decoder is
 * (gltf-decoders.ts). Its wasm comes from beside the chunk: the npm build and the no-build
 * bundle copy it there. A failed start (the wasm did not load) may be tried again by the next file.
 */
export function basisModule(): Promise<BasisModule> {
  basis ??= (async () => {
    const [{ default: createBasisModule }, { default: wasmURL }] = await Promise.all([
      import('./basis-transcoder.js'),
      import('three/examples/jsm/libs/basis/basis_transcoder.wasm?url'),
    ]);
    const module = await createBasisModule({ locateFile: () => wasmURL });
    module.initializeBasis();
    return module;
  })();
  basis.catch(() => { basis = null; });
  return basis;
}
