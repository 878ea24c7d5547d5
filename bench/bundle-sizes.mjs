// node bench/bundle-sizes.mjs <outDir>: builds planar-mirror's no-build bundle (its own
// vite.bundle.config.ts) and a minimal three.js + Reflector + TeapotGeometry bundle with the same
// minifier, and prints their sizes (bytes, gzip level 9) as one JSON line. Run by bench/run.mjs
// in a child process with NODE_ENV=production, so lit resolves to its production build.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..');
const outDir = resolve(process.argv[2] ?? join(here, 'out'));

const gz = (file) => gzipSync(readFileSync(file), { level: 9 }).length;
const pmOut = join(outDir, 'bundle-pm');
await build({
  root,
  configFile: join(root, 'vite.bundle.config.ts'),
  logLevel: 'warn',
  build: { outDir: pmOut, emptyOutDir: true, sourcemap: false },
});
const threeOut = join(outDir, 'bundle-three');
await build({
  root,
  configFile: false,
  logLevel: 'warn',
  publicDir: false,
  build: {
    target: 'es2022',
    outDir: threeOut,
    emptyOutDir: true,
    minify: true,
    rolldownOptions: { output: { minify: true, comments: { legal: true, annotation: false, jsdoc: false } } },
    lib: { entry: join(here, 'three-entry.js'), formats: ['es'], fileName: () => 'three-reflector.bundle.js' },
  },
});
const pmFile = join(pmOut, 'planar-mirror.bundle.js');
const threeFile = join(threeOut, 'three-reflector.bundle.js');
console.log(
  JSON.stringify({
    planarMirror: { bytes: readFileSync(pmFile).length, gzip: gz(pmFile) },
    three: { bytes: readFileSync(threeFile).length, gzip: gz(threeFile) },
  }),
);
