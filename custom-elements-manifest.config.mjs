// @custom-elements-manifest/analyzer: custom-elements.json for <planar-mirror> and <mirror-surface>.
// Attributes and their properties come from the element's attribute table
// (src/element/attribute-table.ts), loaded here through Vite's module runner: the same rows
// that declare the lit properties give the manifest its names, types, defaults and
// descriptions, so nothing is written twice (the analyzer cannot read the computed
// `static properties` itself).

import { posix } from 'node:path';
import { runnerImport } from 'vite';

const runner = { configFile: false, logLevel: 'silent' };
const { module: table } = await runnerImport('./src/element/attribute-table.ts', runner);
const { module: rows } = await runnerImport('./src/element/attribute-spec.ts', runner);
const { module: prose } = await runnerImport('./src/element/attribute-docs.ts', runner);
const { module: unsupported } = await runnerImport('./src/element/unsupported-attributes.ts', runner);
const docOf = (spec) => prose.ATTRIBUTE_DOCS[spec.name];

/** model-viewer's attributes that <planar-mirror> observes only to warn of (each with the reason). */
const UNSUPPORTED = Object.entries(unsupported.UNSUPPORTED_ATTRIBUTES).map(([name, reason]) => ({
  name,
  summary: "model-viewer's; not supported (warns once when set)",
  description: `model-viewer's attribute, not supported: ${reason}. Setting it warns once and does nothing else`,
  type: { text: 'string' },
  jsxType: { text: 'string | boolean' },
}));
const TABLES = {
  'planar-mirror': table.PLANAR_MIRROR_ATTRIBUTE_SPECS,
  'mirror-surface': table.MIRROR_ATTRIBUTE_SPECS,
};

const ELEMENT_MODULES = ['src/element/planar-mirror-element.ts', 'src/element/mirror-surface-element.ts'];
const DEFINE_MODULE = 'src/define.ts';

/** The attribute text of a row's default, as the manifest writes defaults (JSON-quoted), or none. */
const defaultText = (spec) => {
  const text = rows.defaultText(spec);
  return text === null ? undefined : JSON.stringify(text);
};

/** The attribute's type: what its text may be (a boolean is present or absent; a list, numbers in text). */
function attributeType(spec) {
  const { kind, choices } = spec.type;
  if (kind === 'boolean') return 'boolean';
  if (kind === 'choice') return choices.map((c) => `'${c}'`).join(' | ');
  if (kind === 'number') return 'number';
  return 'string';
}

/**
 * What a framework may pass for the attribute or its property (scripts/framework-types.mjs
 * reads it as `jsxType`): a list its text or its numbers, a boolean true / false, a choice one
 * of its words; a number a number (write `alpha={0.3}`).
 */
function jsxType(spec) {
  if (spec.type.input) return spec.type.input;
  switch (spec.type.kind) {
    case 'list':
      return `string | readonly number[]`;
    case 'points':
      return 'string | readonly (readonly [number, number])[] | readonly number[]';
    case 'number':
      return 'number';
    case 'boolean':
      return 'boolean';
    case 'choice':
      return spec.type.choices.map((c) => `'${c}'`).join(' | ');
    default:
      return 'string';
  }
}

/** The manifest's attributes and fields for one element, from its table. */
function tableEntries(specs) {
  const attributes = specs.map((spec) => ({
    name: spec.name,
    summary: docOf(spec).summary,
    description: docOf(spec).doc,
    type: { text: attributeType(spec) },
    default: defaultText(spec),
    fieldName: spec.property,
    jsxType: { text: jsxType(spec) },
  }));
  const fields = specs.map((spec) => ({
    kind: 'field',
    name: spec.property,
    summary: docOf(spec).summary,
    description: docOf(spec).doc,
    type: { text: docOf(spec).type },
    default: defaultText(spec),
    privacy: 'public',
    attribute: spec.name,
    jsxType: { text: jsxType(spec) },
  }));
  return { attributes, fields };
}

/**
 * Module paths as published, from the package root: src/x.ts (not in the package) -> dist/x.js;
 * a re-export's './x.js' is resolved against the module that re-exports it.
 */
function publishedPath(path, from) {
  const resolved = path.startsWith('.') ? posix.join(posix.dirname(from), path) : path.replace(/^\//, '');
  const match = /^src\/(.*)\.[jt]s$/.exec(resolved);
  return match ? `dist/${match[1]}.js` : path;
}

function rewritePaths(value, from) {
  if (Array.isArray(value)) {
    for (const inner of value) rewritePaths(inner, from);
  } else if (value && typeof value === 'object') {
    for (const [key, inner] of Object.entries(value)) {
      if ((key === 'path' || key === 'module') && typeof inner === 'string') value[key] = publishedPath(inner, from);
      else rewritePaths(inner, from);
    }
  }
}

const planarMirrorManifest = {
  name: 'planar-mirror-manifest',
  packageLinkPhase({ customElementsManifest }) {
    const elements = [];
    for (const mod of customElementsManifest.modules) {
      for (const declaration of mod.declarations ?? []) {
        if (!declaration.customElement) continue;
        elements.push({ tagName: declaration.tagName, name: declaration.name, module: mod.path });
        const specs = TABLES[declaration.tagName];
        if (!specs) continue;
        const { attributes, fields } = tableEntries(specs);
        const named = new Set(fields.map((f) => f.name));
        // The DOM's own methods, overridden only to keep late errors, are not the element's API.
        for (const name of ['addEventListener', 'removeEventListener', 'dispatchEvent']) named.add(name);
        // The table's rows replace whatever the analyzer guessed; private members are not the element's API.
        declaration.attributes = declaration.tagName === 'planar-mirror' ? [...attributes, ...UNSUPPORTED] : attributes;
        declaration.members = [
          ...fields,
          ...(declaration.members ?? []).filter((m) => !named.has(m.name) && m.privacy !== 'private' && m.privacy !== 'protected'),
        ];
        // The mixins' class expressions are not a base a page can name.
        declaration.superclass = declaration.tagName === 'planar-mirror' ? { name: 'LitElement', package: 'lit' } : { name: 'ReactiveElement', package: 'lit' };
      }
    }
    // define.ts calls customElements.define(name, constructor) in a helper: name the real tags.
    const defineModule = customElementsManifest.modules.find((mod) => mod.path === DEFINE_MODULE);
    if (defineModule) {
      defineModule.exports = [
        ...(defineModule.exports ?? []).filter((e) => e.kind !== 'custom-element-definition'),
        ...elements.map(({ tagName, name, module }) => ({
          kind: 'custom-element-definition',
          name: tagName,
          declaration: { name, module },
        })),
      ];
    }
    for (const mod of customElementsManifest.modules) rewritePaths(mod, mod.path);
  },
};

export default {
  globs: ['src/index.ts', 'src/define.ts', ...ELEMENT_MODULES],
  outdir: '.',
  litelement: true,
  // package.json names the manifest itself ("customElements"); don't rewrite it during a build.
  packagejson: false,
  plugins: [planarMirrorManifest],
};
