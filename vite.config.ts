import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { siteChrome } from './site/site-chrome.ts';

// The dev server hosts the docs site (the playground at index.html, the other pages in site/)
// and the browser-test pages (tests/browser/pages). It listens on 127.0.0.1 only.
// `vite build` writes the docs site, every page, as a static site into dist-site/.

const root = fileURLToPath(new URL('.', import.meta.url));
const MANIFEST = `${root}custom-elements.json`;
const MANIFEST_MODULE = 'virtual:planar-mirror-manifest';

/**
 * `import manifest from 'virtual:planar-mirror-manifest'`: custom-elements.json, bundled into the
 * reference page. It is generated (gitignored); `npm start` and `build:site` regenerate it, and
 * this generates it when it is missing (a fresh clone running the tests).
 */
function customElementsManifest(): Plugin {
  const resolved = `\0${MANIFEST_MODULE}`;
  return {
    name: 'planar-mirror-manifest',
    resolveId: (id) => (id === MANIFEST_MODULE ? resolved : null),
    load(id) {
      if (id !== resolved) return null;
      if (!existsSync(MANIFEST)) {
        execFileSync(`${root}node_modules/.bin/custom-elements-manifest`, ['analyze', '--quiet'], { cwd: root, stdio: 'inherit' });
      }
      this.addWatchFile(MANIFEST);
      return `export default ${readFileSync(MANIFEST, 'utf8')};`;
    },
  };
}

const page = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

export default defineConfig({
  // Relative asset URLs: the built site works from any folder of a static server.
  base: './',
  plugins: [customElementsManifest(), siteChrome()],
  server: {
    host: '127.0.0.1',
    port: 5173,
    strictPort: false,
    // The browser tests' server (playwright.config.ts) runs without hot reload: a page under test
    // must not reload itself because a source file was saved meanwhile.
    hmr: process.env.PLANAR_MIRROR_TEST_SERVER ? false : undefined,
  },
  preview: { host: '127.0.0.1' },
  // Every dependency the pages import, prepared when the server starts, and no discovery at run
  // time: a dependency found later (the glTF parser is imported lazily, on the first model)
  // makes Vite optimise again under new version hashes, and a page loaded before then fails
  // to import its later chunks ("Failed to fetch dynamically imported module"; a fresh clone's
  // first test run). Pages that import another package must add it here.
  optimizeDeps: {
    noDiscovery: true,
    include: ['lit', 'gl-matrix', '@gltf-transform/core', '@gltf-transform/extensions', 'meshoptimizer/decoder', 'meshoptimizer/simplifier', 'draco3dgltf/draco_decoder_gltf_nodejs.js'],
  },
  build: {
    outDir: 'dist-site',
    target: 'es2022',
    rolldownOptions: {
      input: {
        playground: page('index.html'),
        'getting-started': page('site/getting-started.html'),
        reference: page('site/reference.html'),
        tour: page('site/tour.html'),
        examples: page('site/examples.html'),
      },
    },
  },
});
