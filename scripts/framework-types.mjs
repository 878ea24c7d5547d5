// Framework types and editor data for <planar-mirror> and <mirror-surface>, generated from
// custom-elements.json (run after `npm run build:manifest`): JSX types for React 19 and
// Preact (@wc-toolkit/jsx-types), SolidJS, Vue and Svelte types (the custom-element-*-integration
// tools), VS Code's HTML custom data and JetBrains web-types. They are written to dist/types/
// and shipped (package.json "exports": ./types/*). The tools' CommonJS builds are loaded
// (their ES builds wait on a worker here).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);
const root = fileURLToPath(new URL('..', import.meta.url));
// `--outdir <dir>` writes elsewhere (the type test generates into a temporary folder).
const at = process.argv.indexOf('--outdir');
const outdir = at > 0 ? process.argv[at + 1] : `${root}dist/types`;
// The manifest is generated (gitignored): a fresh clone running the type test has none yet.
if (!existsSync(`${root}custom-elements.json`)) {
  execFileSync(`${root}node_modules/.bin/custom-elements-manifest`, ['analyze', '--quiet'], { cwd: root, stdio: 'inherit' });
}
const manifest = JSON.parse(readFileSync(`${root}custom-elements.json`, 'utf8'));
mkdirSync(outdir, { recursive: true });

// The element classes and event detail types come from the package's main entry.
const globalTypePath = 'planar-mirror';
// Each attribute and property typed as what a framework may pass (the manifest's `jsxType`:
// text or numbers for a list, true / false for a boolean, the words of a choice).
const quiet = { hideLogs: true, useCemTypes: true, typesSrc: 'jsxType' };

const { generateJsxTypes } = require('@wc-toolkit/jsx-types');
generateJsxTypes(manifest, { ...quiet, outdir, fileName: 'react.d.ts', globalTypePath, stronglyTypedEvents: true, modulePath: () => globalTypePath });
// React 19's refs: the tool types `ref` as the element itself or a callback, so
// `ref={useRef<PlanarMirrorElement>(null)}` would not compile; React's own Ref<T> takes a ref
// object, a callback and null. (React 19 binds a custom element's events by their exact names,
// `onload`, `oncamera-change`, which is what the tool types; `onLoad` would never fire.)
const reactTypes = `${outdir}/react.d.ts`;
const generic = '  ref?: (T | ((e: T) => void)) | undefined;';
const react = readFileSync(reactTypes, 'utf8');
if (!react.includes(generic)) throw new Error('framework-types: the generated ref type changed; update scripts/framework-types.mjs');
writeFileSync(reactTypes, react.replace(generic, '  ref?: import("react").Ref<T> | undefined;'));
require('custom-element-solidjs-integration').generateSolidJsTypes(manifest, { ...quiet, outdir, fileName: 'solid.d.ts', globalTypePath });
require('custom-element-vuejs-integration').generateVuejsTypes(manifest, { ...quiet, outdir, fileName: 'vue.d.ts', globalTypePath });
require('custom-element-svelte-integration').generateSvelteTypes(manifest, { ...quiet, outdir, fileName: 'svelte.d.ts', globalTypePath });
require('custom-element-vs-code-integration').generateVsCodeCustomElementData(manifest, { ...quiet, outdir, htmlFileName: 'vscode.html-custom-data.json', cssFileName: 'vscode.css-custom-data.json' });
require('custom-element-jet-brains-integration').generateJetBrainsWebTypes(manifest, { ...quiet, outdir, webTypesFileName: 'web-types.json', packageName: 'planar-mirror', version: JSON.parse(readFileSync(`${root}package.json`, 'utf8')).version });
console.log(`framework types: written to ${outdir}`);
