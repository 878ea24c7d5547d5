// Copies the Basis Universal transcoder (Binomial LLC, Apache-2.0; the build three.js ships in
// three/examples/jsm/libs/basis) into src/loaders/ktx2/basis-transcoder.js as an ES module
// (committed; run again after updating three):
//   node scripts/vendor-basis-transcoder.mjs
// The file is an Emscripten script that exports through CommonJS only, which an ES module
// graph cannot import, so two things change and nothing else:
// - its CommonJS/AMD export lines become `export default BASIS` (the factory);
// - its Node detection is turned off: as an ES module it has no `require`, and the caller
//   passes the wasm's bytes in Node (`wasmBinary`) or its URL in a browser (`locateFile`);
//   the dead Node branch's `require("fs")` / `require("path")` become `undefined`, or a user's
//   bundler resolves them and warns that it externalized `fs` and `path` (issue #29).
// The wasm is not copied: builds take it from three (scripts/dist-draco-wasm.mjs, the bundle's
// Vite plugin), as they take Draco's from draco3dgltf.
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const from = require.resolve('three/examples/jsm/libs/basis/basis_transcoder.js');
const { version } = JSON.parse(readFileSync(new URL('../../../../package.json', `file://${from}`), 'utf8'));
let source = readFileSync(from, 'utf8');
const NODE = /var ENVIRONMENT_IS_NODE=typeof process=="object"[^;]*;/;
if (!NODE.test(source)) throw new Error('vendor-basis-transcoder: the Node detection was not found; check the new build by hand');
source = source.replace(NODE, 'var ENVIRONMENT_IS_NODE=false;');
const REQUIRES = /require\("(?:fs|path)"\)/g;
if (source.match(REQUIRES)?.length !== 2) throw new Error('vendor-basis-transcoder: expected one require("fs") and one require("path"); check the new build by hand');
source = source.replace(REQUIRES, 'undefined');
// Its CommonJS and AMD exports at the end give way to the ES export.
const EXPORTS = /if \(typeof exports === 'object' && typeof module === 'object'\)[\s\S]*$/;
if (!EXPORTS.test(source)) throw new Error('vendor-basis-transcoder: the CommonJS export was not found; check the new build by hand');
source = source.replace(EXPORTS, '');
const header = `/* Basis Universal transcoder, Copyright (C) 2019-2024 Binomial LLC, Apache License 2.0
 * (https://github.com/BinomialLLC/basis_universal/blob/master/LICENSE), the WebAssembly build
 * shipped in three@${version} (examples/jsm/libs/basis). Vendored by
 * scripts/vendor-basis-transcoder.mjs: made an ES module, Node detection (and its requires) off. Do not edit. */
/* eslint-disable */
// @ts-nocheck
`;
writeFileSync(new URL('../src/loaders/ktx2/basis-transcoder.js', import.meta.url), `${header}${source}\nexport default BASIS;\n`);
console.log(`vendor-basis-transcoder: src/loaders/ktx2/basis-transcoder.js from three@${version}`);
