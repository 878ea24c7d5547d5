// After `tsc` (build:lib): the npm build's Draco decoder and Basis transcoder find their wasm
// beside themselves. src/loaders/gltf/gltf-decoders.ts and src/loaders/ktx2/basis-module.ts
// import the wasm's URL with Vite's `?url` suffix, which the dev server, vitest and the no-build
// bundle resolve; other bundlers do not know it. So dist/ gets a copy of each wasm next to the
// module that loads it, and that import becomes the standard
// `new URL('./file.wasm', import.meta.url)`, which webpack, Rollup, Vite, esbuild and browsers
// all resolve. The vendored transcoder script (a .js that tsc does not copy) goes beside it too.
import { copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);
const dist = (path) => fileURLToPath(new URL(`../dist/${path}`, import.meta.url));

/** Copies `specifier`'s wasm beside `module` (a path in dist/) and points its `?url` import there. */
function wasmBeside(module, specifier) {
  const file = specifier.slice(specifier.lastIndexOf('/') + 1);
  const folder = module.slice(0, module.lastIndexOf('/') + 1);
  copyFileSync(require.resolve(specifier), dist(`${folder}${file}`));
  const target = dist(module);
  const source = readFileSync(target, 'utf8');
  const viteImport = `import('${specifier}?url')`;
  if (!source.includes(viteImport)) throw new Error(`dist-draco-wasm: ${target} no longer imports ${viteImport}`);
  writeFileSync(target, source.replace(viteImport, `Promise.resolve({ default: new URL('./${file}', import.meta.url).href })`));
  console.log(`dist-draco-wasm: dist/${folder}${file} and its URL in ${module}`);
}

wasmBeside('loaders/gltf/gltf-decoders.js', 'draco3dgltf/draco_decoder_gltf.wasm');
wasmBeside('loaders/ktx2/basis-module.js', 'three/examples/jsm/libs/basis/basis_transcoder.wasm');
copyFileSync(fileURLToPath(new URL('../src/loaders/ktx2/basis-transcoder.js', import.meta.url)), dist('loaders/ktx2/basis-transcoder.js'));
// Its declarations too: tsc emits none for a hand-written .d.ts, and dist's ktx2-image.d.ts imports them.
copyFileSync(fileURLToPath(new URL('../src/loaders/ktx2/basis-transcoder.d.ts', import.meta.url)), dist('loaders/ktx2/basis-transcoder.d.ts'));
