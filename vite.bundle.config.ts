import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { glslMinify } from './scripts/glsl-minify.ts';

// The no-build embed: ONE minified ES module with lit and gl-matrix inside, for a plain
// <script type="module" src=".../planar-mirror.bundle.js">. It joins tsc's output in dist/
// (the npm build keeps lit and gl-matrix as dependencies), so dist/ is not emptied here.
export default defineConfig({
  publicDir: false,
  // The shaders' comments explain the method in the source; the bundle need not carry them.
  plugins: [glslMinify()],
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
      output: { minify: true, comments: { legal: true, annotation: false, jsdoc: false } },
    },
    lib: {
      entry: fileURLToPath(new URL('src/index.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'planar-mirror.bundle.js',
    },
  },
});
