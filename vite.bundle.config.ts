import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { glslMinify } from './scripts/glsl-minify.ts';

/**
 * gl-matrix builds a few exports (quat.rotationTo, sqlerp, setAxes, vec3/vec4.forEach) with an
 * immediately called function that allocates scratch vectors; unmarked, the bundler must keep
 * them although nothing uses them (about 1.5 KB). Marked pure, they go when unused.
 */
function glMatrixPureIIFEs(): Plugin {
  return {
    name: 'planar-mirror-gl-matrix-pure',
    transform(code, id) {
      if (!/[\\/]gl-matrix[\\/]esm[\\/][^\\/]+\.js$/.test(id)) return null;
      return { code: code.replace(/^export var (\w+) = function \(\) \{$/gm, 'export var $1 = /*#__PURE__*/ function () {'), map: null };
    },
  };
}

/**
 * lit's Node builds for the bundle: they take the browser's HTMLElement and document where
 * there are some and lit's DOM shim where there are none, so `import 'planar-mirror/bundle'`
 * also loads in Node (server-side rendering, tests) as the main entry does; the browser builds
 * extend HTMLElement at import and throw there. `@lit/reactive-element/x.js` → `…/node/x.js`.
 */
function litNodeBuilds(): Plugin {
  const mains: Record<string, string> = { '@lit/reactive-element': 'reactive-element.js', 'lit-html': 'lit-html.js' };
  return {
    name: 'planar-mirror-lit-node-builds',
    enforce: 'pre',
    resolveId(source) {
      // Their DOM shim is for rendering on a server; importing needs two names (scripts/bundle-dom-stub.ts).
      if (source === '@lit-labs/ssr-dom-shim') return fileURLToPath(new URL('scripts/bundle-dom-stub.ts', import.meta.url));
      const match = /^(@lit\/reactive-element|lit-html)(?:\/(.+))?$/.exec(source);
      if (!match || match[2]?.startsWith('node/')) return null;
      return fileURLToPath(new URL(`node_modules/${match[1]}/node/${match[2] ?? mains[match[1]]}`, import.meta.url));
    },
  };
}

/**
 * A decoder's wasm as a file beside the bundle, not inlined: library mode inlines every asset as
 * a data: URL, and Emscripten fetches its wasm, which a page's `connect-src 'self'` refuses for
 * a data: URL (issue #32). The `?url` import of `specifier` becomes a URL beside the chunk (from
 * a variable, so Vite's own `new URL(literal, import.meta.url)` handling does not inline it
 * again), and the file is emitted under its own name: `script-src 'self' 'wasm-unsafe-eval'` is
 * then enough. Draco's decoder (draco3dgltf) and the Basis transcoder (three's build).
 */
function wasmBesideBundle(specifier: string): Plugin {
  const fileName = specifier.slice(specifier.lastIndexOf('/') + 1);
  const id = `\0${fileName}-url`;
  return {
    name: `planar-mirror-wasm-file-${fileName}`,
    enforce: 'pre',
    resolveId(source) {
      return source === `${specifier}?url` ? id : null;
    },
    load(loaded) {
      if (loaded !== id) return null;
      const file = createRequire(import.meta.url).resolve(specifier);
      this.emitFile({ type: 'asset', fileName, source: readFileSync(file) });
      return `const file = ${JSON.stringify(fileName)};\nexport default new URL(file, import.meta.url).href;`;
    },
  };
}

// The no-build embed: ONE minified ES module with lit and gl-matrix inside, for a plain
// <script type="module" src=".../planar-mirror.bundle.js">. It joins tsc's output in dist/
// (the npm build keeps lit and gl-matrix as dependencies), so dist/ is not emptied here.
export default defineConfig({
  publicDir: false,
  // The shaders' comments explain the method in the source; the bundle need not carry them.
  plugins: [
    glslMinify(), glMatrixPureIIFEs(), litNodeBuilds(),
    wasmBesideBundle('draco3dgltf/draco_decoder_gltf.wasm'), wasmBesideBundle('three/examples/jsm/libs/basis/basis_transcoder.wasm'),
  ],
  build: {
    target: 'es2022',
    outDir: 'dist',
    emptyOutDir: false,
    copyPublicDir: false,
    minify: true,
    sourcemap: true,
    reportCompressedSize: true,
    // Library mode keeps whitespace in ES output (for bundlers downstream); this file is the end
    // of the line, so minify it fully, keeping lit's and gl-matrix's licence comments.
    rolldownOptions: {
      // Code the lazily loaded chunks share with the entry (mesh helpers for the OBJ parser)
      // stays in the entry, which may export it for them: the no-build embed is one file until
      // a page loads a model.
      preserveEntrySignatures: 'allow-extension',
      // Frozen tables nobody imports (the teapot's part ranges) are dead code: Object.freeze has
      // no effect but on its argument, and every call of it in src is an expression whose value is kept.
      treeshake: { manualPureFunctions: ['Object.freeze'] },
      output: { minify: true, comments: { legal: true, annotation: false, jsdoc: false } },
    },
    lib: {
      entry: fileURLToPath(new URL('src/bundle.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'planar-mirror.bundle.js',
    },
  },
});
