// After `tsc` (build:lib): a browser copy of Draco's decoder script for dist/.
//
// draco3dgltf ships its glTF decoder as one Emscripten script for Node and browsers alike,
// whose Node branch calls `require("fs")` and `require("path")`. A user's bundler resolves them
// although a browser never runs that branch, and Vite prints "Module "fs" has been externalized
// for browser compatibility" for every app that imports planar-mirror (issue #29). So dist/ gets
// dist/loaders/gltf/draco-decoder-browser.js, that script as an ES module with those two
// modules empty, and the decoder is imported as `#draco-decoder`, which package.json's
// `imports` maps by condition: Node gets draco3dgltf's own script (it reads its wasm with fs),
// everything else the browser copy (it is given its wasm's URL: gltf-decoders.ts).
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { bundleForBrowsers } from './bundle-for-browsers.mjs';

const SPECIFIER = 'draco3dgltf/draco_decoder_gltf_nodejs.js';
const dist = (path) => fileURLToPath(new URL(`../dist/${path}`, import.meta.url));

const imports = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')).imports?.['#draco-decoder'];
if (imports?.node !== SPECIFIER || imports?.default !== './dist/loaders/gltf/draco-decoder-browser.js') {
  throw new Error('dist-draco-browser: package.json must map "#draco-decoder" to draco3dgltf (node) and dist/loaders/gltf/draco-decoder-browser.js (default)');
}

await bundleForBrowsers({
  input: createRequire(import.meta.url).resolve(SPECIFIER),
  stubs: { fs: 'export {};', path: 'export {};' },
  file: dist('loaders/gltf/draco-decoder-browser.js'),
  banner: '/* Draco 3D glTF decoder (draco3dgltf, Apache License 2.0), its browser half: fs and path empty. Made by scripts/dist-draco-browser.mjs. */',
});

const module = dist('loaders/gltf/gltf-decoders.js');
const source = readFileSync(module, 'utf8');
const from = `import('${SPECIFIER}')`;
if (!source.includes(from)) throw new Error(`dist-draco-browser: ${module} no longer imports ${from}`);
writeFileSync(module, source.replace(from, "import('#draco-decoder')"));
console.log('dist-draco-browser: dist/loaders/gltf/draco-decoder-browser.js, imported as #draco-decoder');
