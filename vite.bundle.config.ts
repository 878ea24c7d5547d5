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

// The no-build embed: ONE minified ES module with lit and gl-matrix inside, for a plain
// <script type="module" src=".../planar-mirror.bundle.js">. It joins tsc's output in dist/
// (the npm build keeps lit and gl-matrix as dependencies), so dist/ is not emptied here.
export default defineConfig({
  publicDir: false,
  // The shaders' comments explain the method in the source; the bundle need not carry them.
  plugins: [glslMinify(), glMatrixPureIIFEs()],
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
      entry: fileURLToPath(new URL('src/index.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'planar-mirror.bundle.js',
    },
  },
});
