// After `tsc` (build:lib): glTF-Transform (@gltf-transform/core and /extensions, with the
// property-graph and ktx-parse modules they import) bundled into ONE file of dist/,
// dist/vendor/gltf-transform.js, that the glTF pipeline imports in place of the packages.
//
// Why: @gltf-transform/core's dist holds NodeIO, whose `init()` imports `node:fs` and
// `node:path`. The pipeline only uses WebIO, and a user's bundler drops NodeIO, but it resolves
// the imports first: Vite prints "Module "node:fs" has been externalized for browser
// compatibility" for every app that imports planar-mirror (issue #29). In our copy those two
// imports are rejected promises (NodeIO's `init()` rejects: it reads no files through
// planar-mirror's copy; import @gltf-transform/core for that), so nothing names a Node built-in. The file is ES and side-effect free:
// the user's bundler shakes out what the pipeline does not use, and it joins the lazy parser
// chunk (only gltf-pipeline.js and gltf-physical.js import it, statically), so the model
// request and the parser chunks start as before (issue #30), no chunk in front of them.
//
// The packages stay dependencies: dist's declarations import their types.
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { bundleForBrowsers } from './bundle-for-browsers.mjs';

const dist = fileURLToPath(new URL('../dist/', import.meta.url));
const PACKAGES = ['@gltf-transform/core', '@gltf-transform/extensions'];

/** Every .js under `folder`. */
function scripts(folder) {
  return readdirSync(folder).flatMap((name) => {
    const path = `${folder}${name}`;
    if (statSync(path).isDirectory()) return scripts(`${path}/`);
    return name.endsWith('.js') ? [path] : [];
  });
}

const versions = PACKAGES.map((name) => `${name}@${JSON.parse(readFileSync(new URL(`../node_modules/${name}/package.json`, import.meta.url), 'utf8')).version}`);
const file = `${dist}vendor/gltf-transform.js`;
await bundleForBrowsers({
  input: 'planar-mirror-gltf-transform',
  code: PACKAGES.map((name) => `export * from '${name}';`).join('\n'),
  stubs: { 'node:fs': 'export {};', 'node:path': 'export {};' },
  file,
  banner: `/* glTF-Transform (${versions.join(', ')}), Copyright (c) Don McCurdy, MIT License; property-graph (MIT)
 * and ktx-parse (MIT), the modules they import. Bundled by scripts/dist-gltf-transform.mjs with
 * \`node:fs\` / \`node:path\` stubbed (NodeIO unusable here), so bundlers meet no Node built-in. */`,
});
const out = readFileSync(file, 'utf8');
// (Its comments may name them: an example in NodeIO's says `import fs from 'node:fs/promises'`.)
if (/(?:import\s*\(|require\s*\()\s*["']node:|^(?:import|export)\b[^\n]*["']node:/m.test(out)) throw new Error('dist-gltf-transform: the copy still names a Node built-in');

// The emitted modules import the copy.
let rewritten = 0;
for (const path of scripts(dist)) {
  if (path.includes('/vendor/')) continue;
  const source = readFileSync(path, 'utf8');
  if (!PACKAGES.some((name) => source.includes(`'${name}'`))) continue;
  const depth = path.slice(dist.length).split('/').length - 1;
  const copy = `${depth === 0 ? './' : '../'.repeat(depth)}vendor/gltf-transform.js`;
  let next = source;
  for (const name of PACKAGES) next = next.replaceAll(`from '${name}'`, `from '${copy}'`);
  if (PACKAGES.some((name) => next.includes(`'${name}'`))) throw new Error(`dist-gltf-transform: ${path} names glTF-Transform other than in an import`);
  writeFileSync(path, next);
  rewritten++;
}
if (rewritten === 0) throw new Error('dist-gltf-transform: no module of dist/ imports glTF-Transform; is this script still needed?');
console.log(`dist-gltf-transform: dist/vendor/gltf-transform.js (${versions.join(', ')}), imported by ${rewritten} modules`);
