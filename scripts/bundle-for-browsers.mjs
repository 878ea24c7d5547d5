// One ES module for dist/ bundled from a package, with the Node built-ins it names replaced by
// given code (scripts/dist-gltf-transform.mjs, scripts/dist-draco-browser.mjs): a user's bundler
// then meets no `fs`, `path`, `node:fs`… in planar-mirror, which Vite warns about for every app
// (issue #29). A dynamic `import("name")` of one becomes a rejected promise naming it (as a
// module it would be inlined behind Vite's preload helper). Unminified (the user's bundler
// minifies), no sourcemap, one file. A warning while bundling is an error.
import { build, createLogger } from 'vite';

/**
 * @param {{ input: string, code?: string, stubs: Record<string, string>, file: string, banner: string }} options
 *   `input` a path or specifier; with `code`, a virtual entry of that source. `stubs` maps a
 *   module name to the source that stands for it. `file` the output path.
 */
export async function bundleForBrowsers({ input, code, stubs, file, banner }) {
  const entry = code === undefined ? input : `\0${input}`;
  const logger = createLogger('warn');
  logger.warn = (message) => { throw new Error(`${file}: ${message}`); };
  logger.warnOnce = logger.warn;
  await build({
    configFile: false,
    publicDir: false,
    logLevel: 'warn',
    customLogger: logger,
    plugins: [{
      name: 'planar-mirror-stubs',
      enforce: 'pre',
      resolveId: (source) => (source === entry ? entry : source in stubs ? `\0stub:${source}` : null),
      load: (id) => (id === entry && code !== undefined ? code : id.startsWith('\0stub:') ? stubs[id.slice(6)] : null),
      transform(source) {
        let next = source;
        for (const name of Object.keys(stubs)) {
          const error = `Promise.reject(new Error(${JSON.stringify(`planar-mirror's copy has no ${name} (a browser build)`)}))`;
          next = next.replaceAll(`import("${name}")`, error).replaceAll(`import('${name}')`, error);
        }
        return next === source ? null : { code: next, map: null };
      },
    }],
    build: {
      target: 'es2022',
      outDir: file.slice(0, file.lastIndexOf('/')),
      emptyOutDir: false,
      copyPublicDir: false,
      minify: false,
      sourcemap: false,
      reportCompressedSize: false,
      modulePreload: false,
      rolldownOptions: {
        input: entry,
        preserveEntrySignatures: 'strict',
        output: { format: 'es', entryFileNames: file.slice(file.lastIndexOf('/') + 1), codeSplitting: false, banner },
      },
    },
  });
}
