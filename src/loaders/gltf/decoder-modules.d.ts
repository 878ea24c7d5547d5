// Types for the decoder files loaded on demand (gltf-decoders.ts). draco3dgltf ships no types
// of its own; its Emscripten factory resolves to the module gltf-transform's Draco extension
// takes. `?url` is Vite's asset import: the wasm file's URL after the build.
declare module 'draco3dgltf/draco_decoder_gltf_nodejs.js' {
  const createDecoderModule: (options?: { locateFile?: (file: string) => string }) => Promise<unknown>;
  export default createDecoderModule;
}

declare module 'draco3dgltf/draco_decoder_gltf.wasm?url' {
  const url: string;
  export default url;
}

// The Basis Universal transcoder's wasm (ktx2/basis-module.ts), three's build.
declare module 'three/examples/jsm/libs/basis/basis_transcoder.wasm?url' {
  const url: string;
  export default url;
}
