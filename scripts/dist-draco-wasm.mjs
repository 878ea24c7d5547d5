// After `tsc` (build:lib): the npm build's Draco decoder finds its wasm beside itself.
// src/loaders/gltf/gltf-decoders.ts imports the wasm's URL with Vite's `?url` suffix, which the dev
// server, vitest and the no-build bundle resolve; other bundlers do not know it. So dist/ gets a
// copy of the wasm next to gltf-decoders.js, and that import becomes the standard
// `new URL('./file.wasm', import.meta.url)`, which webpack, Rollup, Vite, esbuild and browsers
// all resolve.
import { copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const WASM = 'draco_decoder_gltf.wasm';
const target = fileURLToPath(new URL('../dist/loaders/gltf/gltf-decoders.js', import.meta.url));
const from = createRequire(import.meta.url).resolve(`draco3dgltf/${WASM}`);
copyFileSync(from, fileURLToPath(new URL(`../dist/loaders/gltf/${WASM}`, import.meta.url)));
const source = readFileSync(target, 'utf8');
const viteImport = `import('draco3dgltf/${WASM}?url')`;
if (!source.includes(viteImport)) throw new Error(`dist-draco-wasm: ${target} no longer imports ${viteImport}`);
writeFileSync(target, source.replace(viteImport, `Promise.resolve({ default: new URL('./${WASM}', import.meta.url).href })`));
console.log(`dist-draco-wasm: dist/loaders/gltf/${WASM} and its URL in gltf-decoders.js`);
